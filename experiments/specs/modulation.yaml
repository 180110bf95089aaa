# The paper's protocol (paper.yaml: the box task with one obstacle, 23 starts, 12 runs per start,
# a cap of 10,000 trials) for reactive obstacle avoidance by DS modulation against learning
# (README, "DS modulation"): the DS alone and the modulated DS with zero trials of learning, and
# CMA-ES and NAC with and without the modulation in their rollouts, on the same starts, seeds and
# budget. Kept apart from paper.yaml so that the default protocol's records (the fixture of
# tests/experiments/protocol_records_test.cpp, whose header holds the spec) stay as they are.
name: modulation
scene: default
demos: {count: 26, seed: 1}
model: {components: 6, samples: 100, init: slices}
problem: {contact: block, dt: 0.02, settle_time: 1.0, alpha: 8.0, beta: 2.0, ds_mode: modulated,
          stop_at_contact: true, c1: 0.05, c2: 20.0, c3: 200.0, scale_final_by_steps: false,
          success_epsilon: 0.01, variance: paper}
starts: all
runs: 12
budget: {trials: 10000, rollouts: 0, wall_time_s: 0}
seed: 1
methods:
  - ds-only
  - modulation
  - cmaes
  - modulation+cmaes
  - nac
  - modulation+nac
quick: {starts: {indices: [1, 9, 16, 20]}, runs: 2, budget: {trials: 2000}}
