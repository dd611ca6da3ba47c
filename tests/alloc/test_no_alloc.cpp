// SPDX-License-Identifier: BSD-3-Clause
// Hot loops allocate nothing: the model derivative, one RK4 step, and a whole simulation
// run with a pre-built policy and a sink writing into preallocated memory. Global operator
// new is replaced in this executable by a counting version; each test counts the
// allocations made between two points after a warm-up call.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "glidetrack/integration/dopri5.h"
#include "glidetrack/integration/plant_step.h"
#include "glidetrack/integration/rk4.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/loop/run_loop.h"
#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/pid.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/simulation/tracking.h"
#include "glidetrack/util/constants.h"

#include "support/counting_allocator.h"

using namespace glidetrack;

namespace {

long allocations() { return glidetrack::test::allocation_count(); }

Vector12 moving_state() {
  Vector12 x;
  x << 0.5, -0.2, 1.0, 0.15, -0.4, 0.3, 0.06, 0.01, 0.005, 0.02, -0.05, 0.04;
  return x;
}

// A proportional pitch and depth law, built before the run: it holds its gains only.
struct PrebuiltPolicy {
  double theta_d = -0.6, z_d = 5.0;
  Input operator()(double, const Vector12& x, const Input&) const {
    return {0.01 * (z_d - x[kZ]), -0.05 * (theta_d - x[kTheta]), 0.2};
  }
};

}  // namespace

TEST(NoAllocation, CounterSeesAllocations) {
  // Given the counting operator new, when a vector is allocated, then the counter moves
  const long before = allocations();
  auto* v = new std::vector<double>(100);
  // The pointer escapes: a new-expression whose result nobody sees may be elided (-O1 does).
  asm volatile("" : : "g"(v) : "memory");
  const long after = allocations();
  delete v;
  EXPECT_GE(after - before, 2);
}

TEST(NoAllocation, ModelDerivative) {
  const GliderModel model(miniglider_params());
  const Input u{0.01, 0.02, 0.3};
  Vector12 x = moving_state(), d;
  model.derivative(x, u, d);  // warm-up
  const long before = allocations();
  for (int i = 0; i < 1000; ++i) {
    x[kTheta] += 1e-4;
    model.derivative(x, u, d);
  }
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_TRUE(d.allFinite());
}

TEST(NoAllocation, Rk4Step) {
  const GliderModel model(miniglider_params());
  const Input u{0.01, 0.02, 0.3};
  Vector12 x = moving_state();
  auto sys = [&](const Vector12& xs, Vector12& dxs, double) { model.derivative(xs, u, dxs); };
  rk4_step(sys, x, 0.0, 0.01);  // warm-up
  const long before = allocations();
  for (int i = 1; i <= 1000; ++i) rk4_step(sys, x, 0.01 * i, 0.01);
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_TRUE(x.allFinite());
}

TEST(NoAllocation, PlantDerivativeAndStep) {
  const GliderModel model(miniglider_params());
  const Input u{0.01, 0.02, 0.3};
  const Eigen::Vector3d current(0.02, -0.01, 0.0);
  Vector13 xq = plant_state(moving_state()), d;
  model.derivative(xq, u, d);  // warm-up
  rk4_plant_step(model, u, current, xq, 0.01);
  const long before = allocations();
  for (int i = 0; i < 1000; ++i) {
    model.derivative(xq, u, d);
    rk4_plant_step(model, u, xq, 0.01);
    rk4_plant_step(model, u, current, xq, 0.01);
  }
  const Vector12 x = euler_state(xq, moving_state());
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_TRUE(d.allFinite());
  EXPECT_TRUE(x.allFinite());
}

TEST(NoAllocation, WholeRk4SimulationRun) {
  // Given a model, settings, a pre-built policy and a preallocated log buffer
  const GliderModel model(miniglider_params());
  SimulationSettings s;
  s.duration = 60.0;
  s.dt = 0.01;
  s.control_period = 0.1;
  const std::size_t rows = static_cast<std::size_t>(std::lround(s.duration / s.control_period)) + 1;
  std::vector<std::array<double, 19>> buffer(rows);
  std::size_t written = 0;
  const PrebuiltPolicy policy;
  auto sink = [&](double t, const Vector12& x, const Input& a, const Input& c) {
    auto& row = buffer[written++];
    row[0] = t;
    for (int i = 0; i < 12; ++i) row[1 + i] = x[i];
    row[13] = a.m0, row[14] = a.rp1, row[15] = a.delta;
    row[16] = c.m0, row[17] = c.rp1, row[18] = c.delta;
  };
  // Warm-up run (first use of any lazily initialised state)
  run_simulation(model, s, moving_state(), Input{}, policy, sink);
  written = 0;
  // When the whole loop runs again
  const long before = allocations();
  const SimulationResult r = run_simulation(model, s, moving_state(), Input{}, policy, sink);
  const long used = allocations() - before;
  // Then it allocated nothing, and it did run to the end
  EXPECT_EQ(used, 0);
  EXPECT_EQ(r.reason, StopReason::kCompleted);
  EXPECT_EQ(written, rows);
}

TEST(NoAllocation, WholeDopri5SimulationRun) {
  const GliderModel model(miniglider_params());
  SimulationSettings s;
  s.duration = 20.0;
  s.dt = 0.1;
  s.control_period = 0.1;
  s.integrator = IntegratorKind::kDopri5;
  s.tolerances = {1e-9, 1e-9};
  long samples = 0;
  const PrebuiltPolicy policy;
  auto sink = [&](double, const Vector12&, const Input&, const Input&) { ++samples; };
  run_simulation(model, s, moving_state(), Input{}, policy, sink);
  const long before = allocations();
  const SimulationResult r = run_simulation(model, s, moving_state(), Input{}, policy, sink);
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_EQ(r.reason, StopReason::kCompleted);
}

TEST(NoAllocation, CsvLogWriteRow) {
  const std::string path = ::testing::TempDir() + "glidetrack_alloc_log.csv";
  CsvLog log(path, std::vector<std::string>(19, "c"));
  std::array<double, 19> row{};
  log.write_row(row.data(), row.size());  // warm-up: the stream buffer is set up here
  const long before = allocations();
  for (int i = 0; i < 1000; ++i) {
    row[0] = 0.01 * i;
    row[5] = -1.0 / (i + 1);
    log.write_row(row.data(), row.size());
  }
  EXPECT_EQ(allocations() - before, 0);
  log.flush();
  std::remove(path.c_str());
}

TEST(NoAllocation, CsvLogWriteRowOfARobotLog) {
  // Given the robot runtime's policy: every row written at once, a sync every 10 rows
  const std::string path = ::testing::TempDir() + "glidetrack_alloc_durable_log.csv";
  CsvLog log(path, std::vector<std::string>(68, "c"), LogPolicy{true, 10});
  std::array<double, 68> row{};
  log.write_row(row.data(), row.size());
  // When 100 rows are written, then nothing is allocated, and every row is in the file
  const long before = allocations();
  for (int i = 0; i < 100; ++i) {
    row[0] = 0.1 * i;
    row[7] = -1.0 / (i + 1);
    log.write_row(row.data(), row.size());
  }
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_EQ(log.rows_written(), 101);
  EXPECT_EQ(log.rows_synced(), 100);
  log.close();
  std::remove(path.c_str());
}

TEST(NoAllocation, ControllerUpdates) {
  // Given each controller built before the loop
  const GliderModel model(miniglider_params());
  BacksteppingConfig full;
  full.errors.c = kPi / 9.0;
  BacksteppingConfig simplified = full;
  simplified.law = BacksteppingLaw::kSimplified;
  simplified.yaw = YawChannel::kFaithful;
  BacksteppingConfig sideslip = full;
  sideslip.yaw = YawChannel::kSideslip;
  BacksteppingConfig recommended = full;  // glide-path scheduling, the governor, every integrator, the observer
  recommended.glide_path.k_t = 2.0;
  recommended.glide_path.k_i = 0.01;
  recommended.integral.cross_track = 0.01;
  recommended.integral.depth = 0.01;
  recommended.glide_path.depth_allowance = 0.1;
  recommended.current_observer.time_constant = 30.0;
  BacksteppingController a(model, full), b(model, simplified), d(model, sideslip), r(model, recommended);
  PidController pid(PidConfig{});
  const LinearGlide ref = linear_glide_reference();
  State s;
  s.x = moving_state();
  const ControlContext ctx{Input{0.005, 0.02, 0.1}, 0.01};
  for (Controller* c : {static_cast<Controller*>(&a), static_cast<Controller*>(&b), static_cast<Controller*>(&d),
                        static_cast<Controller*>(&r), static_cast<Controller*>(&pid)}) {
    c->compute(s, ref.sample(0.0), 0.0, ctx);  // warm-up
    // When it computes 1000 updates, then nothing is allocated
    const long before = allocations();
    Input u;
    for (int i = 1; i <= 1000; ++i) u = c->compute(s, ref.sample(0.01 * i), 0.01 * i, ctx);
    EXPECT_EQ(allocations() - before, 0) << c->name();
    EXPECT_TRUE(std::isfinite(u.m0) && std::isfinite(u.rp1) && std::isfinite(u.delta));
  }
}

TEST(NoAllocation, ClosedLoopTrackingRun) {
  const GliderModel model(miniglider_params());
  BacksteppingConfig cfg;
  cfg.errors.c = kPi / 9.0;
  BacksteppingController c(model, cfg);
  const LinearGlide ref = linear_glide_reference();
  TrackingRunSettings s;
  s.sim.duration = 20.0;
  s.x0[kV1] = 0.05;
  run_tracking(model, c, ref, s, nullptr);  // warm-up
  const long before = allocations();
  const TrackingResult r = run_tracking(model, c, ref, s, nullptr);
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_EQ(r.run.reason, StopReason::kCompleted);
}
