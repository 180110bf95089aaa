# Reuse when the obstacle moves (issue 19): the plate and shelf families of the standard suite
# (the same instances: same families, seed and certificate), learned by nac and cmaes cold and
# warm-started from the solutions of the instances before each one. Run it with
#   imitate suite transfer --config experiments/suites/transfer.yaml --out DIR
# The schema is the suite spec's (suite.hpp, experiment_spec.hpp); transfer.hpp says what runs.
name: transfer
demos: {count: 26, seed: 1}
model: {components: 6, samples: 100, init: slices}
problem: {contact: block, dt: 0.02, alpha: 8.0, beta: 2.0, horizon: fixed, settle_time: 1.0,
          ds_mode: modulated, stop_at_contact: true, c1: 0.05, c2: 20.0, c3: 200.0,
          scale_final_by_steps: false, success_epsilon: 0.01, variance: paper}
runs: 1
budget: {trials: 2000, rollouts: 0, wall_time_s: 0}
seed: 1
suite:
  families: [plate, shelf]
  arms: [hoap3, panda]
  instances: 20
  max_draws: 600
  # The planner stops at 200,000 validity checks (deterministic); the time cap only guards.
  certify: {planning_time: 60, validity_checks: 200000, attempts: 2, recheck: 0.001}
  method_options:
    panda:
      nac: {exploration: 15}
methods: [nac, cmaes]
quick:
  suite: {families: [plate], arms: [hoap3], instances: 4}
  budget: {trials: 300}
