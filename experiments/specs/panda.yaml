# The paper's protocol (IROS 2007, section III-A2) on the Franka Emika Panda: the built-in scene
# `panda` (collision/scenes/panda.yaml: a table, a box to put an object into from above, a plate
# between the 23 starts and the box, self-collision checked), the model learned from the Panda's
# own synthetic demonstrations, and every method of the default protocol (paper.yaml) with the
# same starts, runs, seeds and budget.
name: panda
scene: panda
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
  # The Panda model's GMR spread is about 4x smaller than HOAP-3's (0.026 against 0.098 rad/s
  # RMS), so the default exploration (5 x that spread) makes eNAC's natural-gradient steps ~14x
  # smaller; 15 restores HOAP-3's absolute noise (204/204 runs within 2,000 trials, max 591).
  - {name: nac, options: {exploration: 15}}
  - nac-no-ds
  - nlopt:LN_COBYLA
  - nlopt:LN_SBPLX
  - nlopt:GN_CRS2_LM
  - ipopt
  # About 9% of the Panda's projected plans survive the DS rollout (the projection ignores the DS
  # blend, and the fingers end 4 mm above the box): more independent attempts (each one trial).
  - {name: ompl:RRTConnect:projected, options: {attempts: 200}}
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
