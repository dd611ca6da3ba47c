// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/identification/identification_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "glidetrack/model/vehicle_parameters.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

// A percentage of the tables, "12.34 %" or "+1.25 %"; a value that is not finite reads alone ("inf", "n/a").
std::string percent(double v, bool with_sign) {
  const std::string number = with_sign ? signed_fixed(v, 2) : fixed(v, 2);
  return std::isfinite(v) ? number + " %" : number;
}

const char* verdict(const ParameterIdentifiability& p) {
  if (p.well_determined) return "well determined";
  if (std::isinf(p.std_error)) return "not identifiable";
  return "poorly determined";
}

std::string partner(const IdentificationResult& r, const ParameterIdentifiability& p) {
  if (p.most_correlated < 0) return "-";
  const std::string& name = r.parameters[static_cast<std::size_t>(p.most_correlated)].choice.name;
  if (std::isnan(p.max_correlation)) return name + " (exact trade-off)";
  return name + " (" + signed_fixed(p.max_correlation, 2) + ")";
}

// Which s^2 scales the standard errors: the residuals' own, or the run file's (noise-free logs,
// whose residuals would make every parameter look exact).
std::string residual_variance_text(const IdentifiabilitySettings& s, const IdentifiabilityReport& rep) {
  if (s.residual_variance <= 0.0) return "residual variance s^2 = " + significant(rep.residual_variance, 4);
  return "s^2 = " + significant(rep.residual_variance, 4) +
         " set by the run file (identifiability.residual_variance: the errors at the sensor noise the cost "
         "weights stand for; the residuals alone give s^2 = " +
         significant(rep.residual_variance_estimate, 4) + ")";
}

int weighted_groups(const CostWeights& w) {
  return (w.position > 0.0) + (w.orientation > 0.0) + (w.angular_velocity > 0.0);
}

}  // namespace

const char* parameters_csv_header() {
  return "name,unit,start,swarm,identified,min,max,truth,std_error,relative_std_error,conditional_std_error,"
         "cost_minus,cost_plus,most_correlated,correlation,well_determined";
}

std::string identification_report(const std::string& config_file, const IdentificationProblem& problem,
                                  const IdentificationResult& r, const VehicleParams* truth, double wall_time_s) {
  std::ostringstream o;
  const IdentifiabilitySettings& is = problem.identifiability;
  o << "# Parameter identification (Sec. 5.2)\n\n";
  o << "Run file: `" << config_file << "`. Start vehicle: " << problem.start.name << ".\n\n";
  int fit = 0, hold = 0;
  for (const NamedLog& l : problem.logs) (l.holdout ? hold : fit)++;
  o << "Particle swarm: " << problem.pso.particles << " particles, " << r.pso.history.back().iteration
    << " iterations (stopped on " << r.pso.stop_reason << "), " << r.pso.evaluations << " cost evaluations over " << fit
    << " fitted log(s); " << hold << " held-out log(s). Seed " << problem.pso.seed << ". Wall time "
    << fixed(wall_time_s, 1) << " s.\n\n";
  o << "Levenberg-Marquardt polish of the swarm's best point: " << r.refinement.iterations << " iteration(s), "
    << r.refinement.accepted_steps << " step(s) kept.\n\n";
  o << "Cost J over the fitted logs (mean weighted squared error per sample, after each log's initial-pose "
       "estimate): start "
    << significant(r.cost_start, 6) << ", swarm's best " << significant(r.cost_swarm, 6) << ", identified "
    << significant(r.cost_identified, 6);
  std::vector<double> truth_cost;
  if (truth) {
    std::vector<FlightLog> fit_logs;
    for (const NamedLog& l : problem.logs) {
      const TrajectoryCost one({l.log}, problem.weights, problem.replay);
      truth_cost.push_back(one(*truth));
      if (!l.holdout) fit_logs.push_back(l.log);
    }
    const TrajectoryCost cost(fit_logs, problem.weights, problem.replay);
    o << ", truth vehicle " << significant(cost(*truth), 6);
  }
  o << ". With weights 1/sigma^2 of the sensor noise, residuals that are pure noise give J of about "
    << 3 * weighted_groups(problem.weights) << " (3 per weighted group).\n\n";

  o << "## Parameters\n\n";
  o << "| parameter | unit | start | swarm | identified | min | max |";
  if (truth) o << " truth | error |";
  o << " std. error | relative | if others known | dJ at -" << fixed(100 * is.sensitivity_change, 0) << " % | dJ at +"
    << fixed(100 * is.sensitivity_change, 0) << " % | most correlated with | verdict |\n";
  o << "|---|---|---|---|---|---|---|";
  if (truth) o << "---|---|";
  o << "---|---|---|---|---|---|---|\n";
  int well = 0;
  for (const ParameterResult& p : r.parameters) {
    const ParameterIdentifiability& id = p.identifiability;
    well += id.well_determined;
    o << "| " << p.choice.name << " | " << p.unit << " | " << significant(p.start, 6) << " | "
      << significant(p.swarm, 6) << " | " << significant(p.identified, 6) << " | " << significant(p.choice.min, 6)
      << " | " << significant(p.choice.max, 6) << " |";
    if (truth) {
      const double t = vehicle_parameter(*truth, p.choice.index);
      o << " " << significant(t, 6) << " | "
        << (t != 0.0 ? percent(100.0 * (p.identified - t) / std::abs(t), true) : "n/a") << " |";
    }
    o << " " << significant(id.std_error, 3) << " | " << percent(100.0 * id.relative_std_error, false) << " | "
      << significant(id.conditional_std_error, 3) << " | " << significant(id.cost_minus, 4) << " | "
      << significant(id.cost_plus, 4) << " | " << partner(r, id) << " | " << verdict(id) << " |\n";
  }
  o << "\n" << well << " of " << r.parameters.size() << " parameters are well determined.\n\n";
  o << "How to read the table (docs/identification.md): *std. error* is the marginal standard error from the "
       "Gauss-Newton information matrix of the weighted residuals at the identified vehicle, scaled by the "
    << residual_variance_text(is, r.identifiability)
    << "; it accounts for every other chosen parameter being estimated as well. *If others known* is the "
       "error with all other parameters fixed: a large ratio between the two means the logs see the parameter "
       "but cannot tell it apart from its most correlated partner. A parameter is **well determined** when its "
       "relative standard error is at most "
    << significant(100.0 * is.well_determined_rel_se, 3)
    << " %. *Not identifiable* means a direction of zero curvature of the cost (an exact trade-off). *dJ* "
       "is the change of J when the parameter alone is moved by the stated fraction. The information matrix has "
       "rank "
    << r.identifiability.rank << " of " << r.parameters.size() << ".\n\n";
  bool damping_chosen = false;
  for (const ParameterResult& p : r.parameters)
    damping_chosen = damping_chosen || p.choice.name.rfind("K_q", 0) == 0;
  o << "The damping coefficients K_q1..3 cannot be fitted from static CFD or tow-tank tables (their body "
       "rates are zero); trajectories are the only source for them"
    << (damping_chosen ? ", and this run identifies them from the logs.\n\n" : ". This run keeps them at their start values.\n\n");

  o << "## Logs\n\n";
  o << "| log | role | samples | J start | J identified |" << (truth ? " J truth |" : "")
    << " RMS position start [m] | RMS position identified [m] | RMS attitude start [deg] | RMS attitude identified "
       "[deg] | RMS rate start [rad/s] | RMS rate identified [rad/s] |\n";
  o << "|---|---|---|---|---|" << (truth ? "---|" : "") << "---|---|---|---|---|---|\n";
  const auto rms = [](const ReplayErrors& e, double value, int decimals, double unit) {
    if (e.samples == 0) return std::string("n/a (no replay)");
    return fixed(unit * value, decimals) + (e.diverged ? " (diverged)" : "");
  };
  for (std::size_t i = 0; i < r.logs.size(); ++i) {
    const LogResult& l = r.logs[i];
    o << "| " << l.name << " | " << (l.holdout ? "held out" : "fitted") << " | " << l.samples << " | "
      << significant(l.cost_start, 4) << " | " << significant(l.cost_identified, 4) << " | ";
    if (truth) o << significant(truth_cost[i], 4) << " | ";
    o << rms(l.errors_start, l.errors_start.position, 4, 1.0) << " | "
      << rms(l.errors_identified, l.errors_identified.position, 4, 1.0) << " | "
      << rms(l.errors_start, l.errors_start.orientation, 3, kDegPerRad) << " | "
      << rms(l.errors_identified, l.errors_identified.orientation, 3, kDegPerRad) << " | "
      << rms(l.errors_start, l.errors_start.angular_velocity, 4, 1.0) << " | "
      << rms(l.errors_identified, l.errors_identified.angular_velocity, 4, 1.0) << " |\n";
  }
  o << "\nRMS errors are per axis, over every sample of the log, after the log's initial-pose estimate. "
       "*Diverged* or *no replay*: the replay turned non-finite, or the vehicle has no steady glide for the "
       "log's initial inputs (replay.initial_state: steady_glide); the cost then counts "
    << significant(kDivergedSampleCost, 1)
    << " per sample not reached. Plots: `convergence.png` (best and median cost "
       "against iteration) and `overlay_<log>.png` (measured and simulated states), made by "
       "`scripts/plot_identification.py`.\n";
  return o.str();
}

void write_identification_outputs(const std::string& dir, const std::string& config_file,
                                  const IdentificationProblem& problem, const IdentificationResult& r,
                                  const VehicleParams* truth, double wall_time_s) {
  namespace fs = std::filesystem;
  const auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };

  VehicleParams identified = r.identified;
  identified.name = problem.start.name + " (identified)";
  write_vehicle_file(identified, path("vehicle.yaml"));

  write_text_file(path("report.md"), identification_report(config_file, problem, r, truth, wall_time_s));
  {
    std::string out = std::string(parameters_csv_header()) + "\n";
    // Numbers to 17 digits, which read back exactly; a missing truth is "nan".
    const auto cell = [](double v) { return significant(v, 17, kInMessage) + ","; };
    for (const ParameterResult& p : r.parameters) {
      const ParameterIdentifiability& id = p.identifiability;
      const double t = truth ? vehicle_parameter(*truth, p.choice.index) : std::nan("");
      const std::string partner_name =
          id.most_correlated >= 0 ? r.parameters[static_cast<std::size_t>(id.most_correlated)].choice.name : "";
      out += p.choice.name + "," + p.unit + "," + cell(p.start) + cell(p.swarm) + cell(p.identified) +
             cell(p.choice.min) + cell(p.choice.max) + cell(t) + cell(id.std_error) + cell(id.relative_std_error) +
             cell(id.conditional_std_error) + cell(id.cost_minus) + cell(id.cost_plus) + partner_name + "," +
             cell(id.max_correlation) + (id.well_determined ? "1" : "0") + "\n";
    }
    write_text_file(path("parameters.csv"), out);
  }
  {
    CsvLog log(path("convergence.csv"), {"iteration", "best_cost", "median_cost", "evaluations", "elapsed_s"});
    for (const PsoIteration& h : r.pso.history) {
      const double row[5] = {static_cast<double>(h.iteration), h.best_cost, h.median_cost,
                             static_cast<double>(h.evaluations), h.elapsed_s};
      log.write_row(row, 5);
    }
    log.close();
  }
  {
    CsvLog log(path("logs.csv"), {"holdout", "samples", "cost_start", "cost_identified", "rms_position_start",
                                  "rms_position_identified", "rms_orientation_start", "rms_orientation_identified",
                                  "rms_angular_velocity_start", "rms_angular_velocity_identified"});
    for (const LogResult& l : r.logs) {
      const double row[10] = {l.holdout ? 1.0 : 0.0, static_cast<double>(l.samples), l.cost_start, l.cost_identified,
                              l.errors_start.position, l.errors_identified.position, l.errors_start.orientation,
                              l.errors_identified.orientation, l.errors_start.angular_velocity,
                              l.errors_identified.angular_velocity};
      log.write_row(row, 10);
    }
    log.close();
    // The log names, in the same order (CsvLog writes numbers only).
    std::string names;
    for (const LogResult& l : r.logs) names += l.name + "\n";
    write_text_file(path("logs.txt"), names);
  }
  static const char* channels[9] = {"x", "y", "z", "phi", "theta", "psi", "w1", "w2", "w3"};
  static const int state_index[9] = {kX, kY, kZ, kPhi, kTheta, kPsi, kW1, kW2, kW3};
  for (std::size_t i = 0; i < r.logs.size(); ++i) {
    const LogResult& l = r.logs[i];
    const FlightLog& log = problem.logs[i].log;
    std::vector<std::string> header = {"t"};
    for (const char* c : channels)
      for (const char* suffix : {"_meas", "_start", "_id"}) header.push_back(std::string(c) + suffix);
    CsvLog out(path("overlay_" + l.name + ".csv"), header);
    std::vector<double> row(header.size());
    for (std::size_t k = 0; k < log.size(); ++k) {
      row[0] = log.t[k];
      for (int c = 0; c < 9; ++c) {
        const bool measured = c < 3 ? log.has_position : c < 6 ? true : log.has_angular_velocity;
        row[static_cast<std::size_t>(1 + 3 * c)] = measured ? log.x[k][state_index[c]] : std::nan("");
        row[static_cast<std::size_t>(2 + 3 * c)] = l.simulated_start[k][state_index[c]];
        row[static_cast<std::size_t>(3 + 3 * c)] = l.simulated_identified[k][state_index[c]];
      }
      out.write_row(row.data(), row.size());
    }
    out.close();
  }
}

}  // namespace glidetrack
