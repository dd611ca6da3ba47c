// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/references/feasibility.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/interrupt.h"

namespace glidetrack {

namespace {

constexpr int kIssues = 7;

template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

// A number of the report: `decimals` after the point (util/format.h, fixed) while it is below
// 1e9 in magnitude, else 6 significant digits, so a value of 1e300 prints as "1e+300" and not as
// 301 digits.
std::string num(double v, int decimals) {
  return std::abs(v) < 1e9 || !std::isfinite(v) ? fixed(v, decimals, kInMessage) : significant(v, 6, kInMessage);
}

// A solver reason with its numbers removed, so that runs of one kind of failure merge.
std::string reason_kind(const std::string& reason) {
  std::string kind;
  bool after_digit = false;
  for (const char c : reason) {
    const bool digit = c >= '0' && c <= '9';
    if (digit || c == '.' || c == '+' || c == '-' || (c == 'e' && after_digit)) {
      after_digit = digit || (after_digit && c != ' ');
      continue;
    }
    after_digit = false;
    kind.push_back(c);
  }
  return kind;
}

// Distance outside [lo, hi], signed: > 0 above hi, < 0 below lo, 0 inside.
double excess(double v, double lo, double hi) { return v > hi ? v - hi : (v < lo ? v - lo : 0.0); }

}  // namespace

const char* to_string(FeasibilityIssue issue) {
  switch (issue) {
    case FeasibilityIssue::kNoSteadyGlide: return "no steady glide";
    case FeasibilityIssue::kM0Range: return "m0 out of range";
    case FeasibilityIssue::kRp1Range: return "rp1 out of range";
    case FeasibilityIssue::kM0Rate: return "m0 rate above limit";
    case FeasibilityIssue::kRp1Rate: return "rp1 rate above limit";
    case FeasibilityIssue::kPitchNearVertical: return "|theta_d| near pi/2";
    case FeasibilityIssue::kPitchMismatch: return "theta_d differs from the steady-glide pitch";
  }
  return "?";
}

double FeasibilityReport::time_with(FeasibilityIssue issue) const {
  double total = 0.0;
  for (const auto& iv : intervals)
    if (iv.issue == issue) total += iv.t_end - iv.t_begin + settings.dt;
  return total;
}

FeasibilityReport check_feasibility(const GliderModel& model, const ActuatorLimits& limits, const Reference& reference,
                                    const FeasibilitySettings& settings) {
  validate(limits);
  const FeasibilitySettings& st = settings;
  if (!(std::isfinite(st.t_begin) && std::isfinite(st.t_end) && st.t_end > st.t_begin))
    throw std::invalid_argument("feasibility: need finite t_begin < t_end");
  if (!(std::isfinite(st.dt) && st.dt > 0.0)) throw std::invalid_argument("feasibility: dt must be > 0");
  if (!(st.theta_margin >= 0.0 && st.theta_margin < kPi / 2.0))
    throw std::invalid_argument("feasibility: theta_margin must be in [0, pi/2)");
  if (!(st.pitch_tolerance > 0.0)) throw std::invalid_argument("feasibility: pitch_tolerance must be > 0");
  if (!(st.min_speed > 0.0)) throw std::invalid_argument("feasibility: min_speed must be > 0");

  FeasibilityReport report;
  report.reference = reference.name();
  report.settings = st;
  const long n = std::lround(std::floor((st.t_end - st.t_begin) / st.dt + 1e-9)) + 1;
  report.samples.resize(static_cast<std::size_t>(n));
  std::vector<std::string> reasons(static_cast<std::size_t>(n));

  for (long k = 0; k < n; ++k) {
    // A stop request is honoured between samples (each is an equilibrium solve).
    if ((k & 1023) == 0) check_interrupt();
    FeasibilitySample& s = report.samples[static_cast<std::size_t>(k)];
    s.t = st.t_begin + static_cast<double>(k) * st.dt;
    const ReferenceSample r = reference.sample(s.t);
    const double horizontal = std::hypot(r.P_dot[0], r.P_dot[1]);
    s.V = std::hypot(horizontal, r.P_dot[2]);
    s.glide_angle = std::atan2(-r.P_dot[2], horizontal);
    s.theta_d = r.P[3];
    if (s.V < st.min_speed) {
      reasons[static_cast<std::size_t>(k)] = "reference at rest";
      continue;
    }
    const SteadyGlideResult g = inverse_steady_glide(model, s.glide_angle, s.V, st.bounds);
    if (!g) {
      reasons[static_cast<std::size_t>(k)] = g.reason;
      continue;
    }
    s.has_glide = true;
    s.m0 = g.glide->m0;
    s.rp1 = g.glide->rp1;
    s.theta_steady = g.glide->theta;
  }
  // Rates of the needed inputs by central differences (one-sided at the ends of a run).
  for (long k = 0; k < n; ++k) {
    auto& s = report.samples[static_cast<std::size_t>(k)];
    if (!s.has_glide) continue;
    const bool prev = k > 0 && report.samples[static_cast<std::size_t>(k - 1)].has_glide;
    const bool next = k + 1 < n && report.samples[static_cast<std::size_t>(k + 1)].has_glide;
    if (!prev && !next) continue;
    const auto& a = report.samples[static_cast<std::size_t>(prev ? k - 1 : k)];
    const auto& b = report.samples[static_cast<std::size_t>(next ? k + 1 : k)];
    const double span = b.t - a.t;
    s.m0_rate = (b.m0 - a.m0) / span;
    s.rp1_rate = (b.rp1 - a.rp1) / span;
  }

  // Per sample and issue: the signed value that is out of bounds, or 0 if fine.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  report.m0_min = report.rp1_min = std::numeric_limits<double>::infinity();
  report.m0_max = report.rp1_max = -std::numeric_limits<double>::infinity();
  std::vector<std::array<double, kIssues>> flag(static_cast<std::size_t>(n));
  std::vector<std::array<bool, kIssues>> on(static_cast<std::size_t>(n));
  long flagged = 0;
  const double theta_warn = kPi / 2.0 - st.theta_margin;
  for (long k = 0; k < n; ++k) {
    const auto& s = report.samples[static_cast<std::size_t>(k)];
    auto& f = flag[static_cast<std::size_t>(k)];
    auto& o = on[static_cast<std::size_t>(k)];
    f.fill(0.0);
    o.fill(false);
    o[static_cast<int>(FeasibilityIssue::kNoSteadyGlide)] = !s.has_glide;
    f[static_cast<int>(FeasibilityIssue::kNoSteadyGlide)] = nan;
    if (std::abs(s.theta_d) > theta_warn) {
      o[static_cast<int>(FeasibilityIssue::kPitchNearVertical)] = true;
      f[static_cast<int>(FeasibilityIssue::kPitchNearVertical)] = s.theta_d;
    }
    if (s.has_glide) {
      report.m0_min = std::min(report.m0_min, s.m0);
      report.m0_max = std::max(report.m0_max, s.m0);
      report.rp1_min = std::min(report.rp1_min, s.rp1);
      report.rp1_max = std::max(report.rp1_max, s.rp1);
      const double mismatch = s.theta_d - s.theta_steady;
      report.max_pitch_mismatch = std::max(report.max_pitch_mismatch, std::abs(mismatch));
      const std::array<std::pair<FeasibilityIssue, double>, 5> checks = {{
          {FeasibilityIssue::kM0Range, excess(s.m0, limits.m0.min, limits.m0.max) != 0.0 ? s.m0 : 0.0},
          {FeasibilityIssue::kRp1Range, excess(s.rp1, limits.rp1.min, limits.rp1.max) != 0.0 ? s.rp1 : 0.0},
          {FeasibilityIssue::kM0Rate, std::abs(s.m0_rate) > limits.m0.rate ? s.m0_rate : 0.0},
          {FeasibilityIssue::kRp1Rate, std::abs(s.rp1_rate) > limits.rp1.rate ? s.rp1_rate : 0.0},
          {FeasibilityIssue::kPitchMismatch, std::abs(mismatch) > st.pitch_tolerance ? mismatch : 0.0},
      }};
      for (const auto& [issue, value] : checks) {
        if (value != 0.0) {
          o[static_cast<int>(issue)] = true;
          f[static_cast<int>(issue)] = value;
        }
      }
    }
    if (std::any_of(o.begin(), o.end(), [](bool b) { return b; })) ++flagged;
  }
  if (report.m0_min > report.m0_max) report.m0_min = report.m0_max = report.rp1_min = report.rp1_max = nan;
  report.flagged_time = static_cast<double>(flagged) * st.dt;

  // Merge consecutive flagged samples into intervals, issue by issue.
  for (int i = 0; i < kIssues; ++i) {
    const auto issue = static_cast<FeasibilityIssue>(i);
    for (long k = 0; k < n;) {
      if (!on[static_cast<std::size_t>(k)][i]) {
        ++k;
        continue;
      }
      FeasibilityInterval iv;
      iv.issue = issue;
      iv.t_begin = report.samples[static_cast<std::size_t>(k)].t;
      iv.worst = flag[static_cast<std::size_t>(k)][i];
      const bool no_glide = issue == FeasibilityIssue::kNoSteadyGlide;
      const std::string kind = no_glide ? reason_kind(reasons[static_cast<std::size_t>(k)]) : std::string();
      long j = k;
      for (; j < n && on[static_cast<std::size_t>(j)][i]; ++j) {
        // A run of missing glides ends where the solver's reason changes kind.
        if (no_glide && reason_kind(reasons[static_cast<std::size_t>(j)]) != kind) break;
        const double v = flag[static_cast<std::size_t>(j)][i];
        if (std::abs(v) > std::abs(iv.worst)) iv.worst = v;
      }
      iv.t_end = report.samples[static_cast<std::size_t>(j - 1)].t;
      if (no_glide) {
        double g_lo = std::numeric_limits<double>::infinity(), g_hi = -g_lo, v_lo = g_lo, v_hi = -g_lo;
        for (long q = k; q < j; ++q) {
          const auto& sq = report.samples[static_cast<std::size_t>(q)];
          g_lo = std::min(g_lo, sq.glide_angle);
          g_hi = std::max(g_hi, sq.glide_angle);
          v_lo = std::min(v_lo, sq.V);
          v_hi = std::max(v_hi, sq.V);
        }
        // + 0.0 turns a -0 into 0 for printing.
        iv.detail = "glide angle " + num(g_lo * kDegPerRad + 0.0, 1) + " to " + num(g_hi * kDegPerRad + 0.0, 1) +
                    " deg at V " + num(v_lo, 3) + " to " + num(v_hi, 3) + " m/s";
        iv.reason = reasons[static_cast<std::size_t>(k)];
      }
      switch (issue) {
        case FeasibilityIssue::kM0Range:
          iv.detail = "range [" + num(limits.m0.min * 1e3, 1) + ", " + num(limits.m0.max * 1e3, 1) + "] g";
          break;
        case FeasibilityIssue::kRp1Range:
          iv.detail = "range [" + num(limits.rp1.min * 1e3, 1) + ", " + num(limits.rp1.max * 1e3, 1) + "] mm";
          break;
        case FeasibilityIssue::kM0Rate: iv.detail = "limit " + num(limits.m0.rate * 1e3, 2) + " g/s"; break;
        case FeasibilityIssue::kRp1Rate: iv.detail = "limit " + num(limits.rp1.rate * 1e3, 1) + " mm/s"; break;
        case FeasibilityIssue::kPitchNearVertical: iv.detail = "threshold " + num(theta_warn * kDegPerRad, 1) + " deg"; break;
        case FeasibilityIssue::kPitchMismatch:
          iv.detail = "tolerance " + num(st.pitch_tolerance * kDegPerRad, 1) + " deg";
          break;
        case FeasibilityIssue::kNoSteadyGlide: break;
      }
      report.intervals.push_back(iv);
      k = j;
    }
  }

  std::ostringstream out;
  out << "reference " << report.reference << ", t in [" << format("%g", st.t_begin) << ", " << format("%g", st.t_end)
      << "] s every " << format("%g", st.dt) << " s: ";
  out << (report.feasible() ? "flyable in steady glide within the limits\n" : "NOT flyable in steady glide everywhere\n");
  if (std::isfinite(report.m0_min)) {
    out << "  needed m0 in [" << num(report.m0_min * 1e3, 2) << ", " << num(report.m0_max * 1e3, 2) << "] g (limits ["
        << num(limits.m0.min * 1e3, 1) << ", " << num(limits.m0.max * 1e3, 1) << "] g)\n";
    out << "  needed rp1 in [" << num(report.rp1_min * 1e3, 2) << ", " << num(report.rp1_max * 1e3, 2)
        << "] mm (limits [" << num(limits.rp1.min * 1e3, 1) << ", " << num(limits.rp1.max * 1e3, 1) << "] mm)\n";
    out << "  max |theta_d - theta_steady| = " << num(report.max_pitch_mismatch * kDegPerRad, 2) << " deg\n";
  } else {
    out << "  no sample has a steady glide\n";
  }
  out << "  flagged " << num(report.flagged_time, 1) << " s of " << num(static_cast<double>(n) * st.dt, 1) << " s\n";
  constexpr std::size_t kMaxListed = 6;
  for (int i = 0; i < kIssues; ++i) {
    const auto issue = static_cast<FeasibilityIssue>(i);
    std::size_t count = 0;
    std::string last_kind;
    for (const auto& iv : report.intervals) {
      if (iv.issue != issue) continue;
      if (count == 0)
        out << "  " << to_string(issue) << ": " << num(report.time_with(issue), 1) << " s total\n";
      if (count < kMaxListed) {
        out << "    [" << num(iv.t_begin, 1) << ", " << num(iv.t_end, 1) << "] s";
        switch (issue) {
          case FeasibilityIssue::kM0Range: out << ", worst " << num(iv.worst * 1e3, 2) << " g"; break;
          case FeasibilityIssue::kRp1Range: out << ", worst " << num(iv.worst * 1e3, 2) << " mm"; break;
          case FeasibilityIssue::kM0Rate: out << ", worst " << num(iv.worst * 1e3, 3) << " g/s"; break;
          case FeasibilityIssue::kRp1Rate: out << ", worst " << num(iv.worst * 1e3, 2) << " mm/s"; break;
          case FeasibilityIssue::kPitchNearVertical:
          case FeasibilityIssue::kPitchMismatch: out << ", worst " << num(iv.worst * kDegPerRad, 2) << " deg"; break;
          case FeasibilityIssue::kNoSteadyGlide: break;
        }
        if (!iv.detail.empty()) out << " (" << iv.detail << ")";
        out << "\n";
        // The solver's reason, once per run of intervals failing for the same kind of reason.
        if (!iv.reason.empty() && reason_kind(iv.reason) != last_kind) {
          out << "      solver: " << iv.reason << "\n";
          last_kind = reason_kind(iv.reason);
        }
      } else if (count == kMaxListed) {
        out << "    ...\n";
      }
      ++count;
    }
  }
  report.summary = out.str();
  return report;
}

}  // namespace glidetrack
