# Tunes Seawing's `recommended` preset (config/controllers/seawing.yaml) on the train split of
# its benchmark (config/benchmarks/seawing.yaml), as config/tuning/recommended.yaml does for the
# Miniglider: the particle swarm of Sec. 5.2, with the preset's own values as one of its
# starting points, ranks each candidate against min(baseline, PID) on every feasible case and
# minimises median ratio + p90 ratio + share of cases lost. The test split is never flown.
# Run with
#   glidetrack tune config/tuning/seawing_recommended.yaml --out out/tune_seawing
kind: tuning
name: "Seawing recommended on the train split"
description: "Glide-path scheduling, cross-track integral and the rolling-mass turn-rate channel of the recommended design on Seawing."
benchmark: ../benchmarks/seawing.yaml
split: train
cases: 100
controller_presets: ../controllers/seawing.yaml
preset: recommended
parameters:                        # key path in the preset: [lower, upper]
  glide_path.k_t: [0.005, 0.5]     # [1/m]
  glide_path.k_i: [0.0, 0.001]     # [1/(m s)]
  glide_path.max_ratio: [0.1, 0.95]
  glide_path.fold_margin: [0.0, 3.0]  # the shallowest scheduled glide: 1 + this times the model's
  integral.cross_track: [0.0, 0.005]  # [1/s]
  turn_rate.k_psi: [0.005, 0.1]    # [1/s]
  turn_rate.heading_distance: [2.0, 40.0]  # [m]
  turn_rate.tail_budget: [0.3, 1.0]
  turn_rate.lookahead: [5.0, 80.0] # [m]
objective: {median: 1.0, p90: 1.0, losses: 1.0}
pso: {particles: 12, iterations: 10, seed: 1}
