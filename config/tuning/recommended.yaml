# Tunes the `recommended` preset of the tank experiments (config/controllers/experiment.yaml) on
# the tracking benchmark's train split: the particle swarm of Sec. 5.2, with the preset's own
# values as one of its starting points, ranks each candidate against min(baseline, PID) on
# every feasible case among the first `cases` and minimises
#   median ratio + p90 ratio + share of cases lost.
# The test split is never flown. Run with
#   glidetrack tune config/tuning/recommended.yaml --out out/tune_recommended
kind: tuning
name: "recommended on the train split"
description: "Glide-path scheduling, cross-track integral and the turn-rate channel of the recommended design."
benchmark: ../benchmarks/tracking.yaml
split: train
cases: 250
controller_presets: ../controllers/experiment.yaml
preset: recommended
parameters:                        # key path in the preset: [lower, upper]
  glide_path.k_t: [0.05, 6.0]      # [1/m]
  glide_path.k_i: [0.0, 0.02]      # [1/(m s)]
  glide_path.max_ratio: [0.1, 0.95]
  glide_path.fold_margin: [0.0, 1.0]
  integral.cross_track: [0.0, 0.1] # [1/s]
  turn_rate.k_psi: [0.05, 0.5]     # [1/s]
  turn_rate.heading_distance: [0.1, 1.0]  # [m]
  turn_rate.tail_budget: [0.3, 1.0]
  turn_rate.lookahead: [1.0, 3.0]  # [m]; shorter aims make estimate noise turn the tail
objective: {median: 1.0, p90: 1.0, losses: 1.0}
pso: {particles: 16, iterations: 14, seed: 1}
