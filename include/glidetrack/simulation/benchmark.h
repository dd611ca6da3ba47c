// SPDX-License-Identifier: BSD-3-Clause
// The tracking benchmark: closed-loop tracking cases generated from a seed, each a reference
// of one of several families in any heading and sense of turn, an initial offset and heading
// error, a perturbed plant and optionally a water current. Every controller flies every case
// on the true state; the report ranks each controller against the best of the others on the
// same case (docs/benchmark.md).
//
// Case k of a split is drawn from its own random stream Rng::stream(split seed, k), so it is
// the same case whatever the shard, the thread count or the number of cases around it.
// Results and files do not depend on the thread count, and a run split into shards and
// merged gives the same bytes as one run.
//
// One header per part, in the order a run uses them:
//   benchmark_spec.h    the benchmark file: controllers, splits, families, draws
//   benchmark_case.h    the case generator
//   benchmark_run.h     the feasibility label and the runner: every controller on every case
//   benchmark_shards.h  shards, their partial results (shard.json) and the merge
//   benchmark_report.h  the ranking, summary.md and cases.csv
#pragma once

#include "glidetrack/simulation/benchmark_case.h"
#include "glidetrack/simulation/benchmark_report.h"
#include "glidetrack/simulation/benchmark_run.h"
#include "glidetrack/simulation/benchmark_shards.h"
#include "glidetrack/simulation/benchmark_spec.h"
