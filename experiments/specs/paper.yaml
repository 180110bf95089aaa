# The paper's protocol (IROS 2007, section III-A2): the box task with one obstacle, 23 starts
# on a vertical line (1 = lowest), 12 runs per start, a cap of 10,000 trials; every method of the
# comparison on the same starts, seeds and budget.
name: paper
scene: default
demos: {count: 26, seed: 1}
model: {components: 6, samples: 100, init: slices}
problem: {contact: block, dt: 0.02, alpha: 8.0, beta: 2.0, horizon: fixed, settle_time: 1.0,
          ds_mode: modulated, stop_at_contact: true, c1: 0.05, c2: 20.0, c3: 200.0,
          scale_final_by_steps: false, success_epsilon: 0.01, variance: paper}
starts: all
runs: 12
budget: {trials: 10000, rollouts: 0, wall_time_s: 0}
seed: 1
methods:
  - ds-only
  - nac
  - nac-no-ds
  - nlopt:LN_COBYLA
  - nlopt:LN_SBPLX
  - nlopt:GN_CRS2_LM
  - ipopt
  - ompl:RRTConnect:projected
  - ompl+nac
  - pibb
  - power
  - cmaes
  - xnes
  # Reactive avoidance by DS modulation (Khansari-Zadeh and Billard 2012): zero trials, and
  # CMA-ES learning the means with modulation in every rollout.
  - modulation
  - modulation+cmaes
quick: {starts: {indices: [1, 9, 16, 20]}, runs: 2, budget: {trials: 2000}}
