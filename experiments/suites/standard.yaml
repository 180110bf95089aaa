# The standard benchmark suite (issue 14): five scene families, both built-in arms, 20 certified
# instances per family and arm, one start each; every method of the default protocol plus
# nac-shared, one run per instance, a cap of 2,000 trials. Schema: suite.hpp and
# experiment_spec.hpp (experiments/include/imitate/experiments/).
name: standard
demos: {count: 26, seed: 1}
model: {components: 6, samples: 100, init: slices}
problem: {contact: block, dt: 0.02, alpha: 8.0, beta: 2.0, horizon: fixed, settle_time: 1.0,
          ds_mode: modulated, stop_at_contact: true, c1: 0.05, c2: 20.0, c3: 200.0,
          scale_final_by_steps: false, success_epsilon: 0.01, variance: paper}
runs: 1
budget: {trials: 2000, rollouts: 0, wall_time_s: 0}
seed: 1
suite:
  families: [plate, shelf, slot, bar, clutter]
  arms: [hoap3, panda]
  instances: 20
  max_draws: 600
  # The planner stops at 200,000 validity checks (deterministic); the time cap only guards.
  certify: {planning_time: 60, validity_checks: 200000, attempts: 2, recheck: 0.001}
  # The Panda's exploration scale from experiments/specs/panda.yaml (its GMR spread is ~4x
  # smaller than HOAP-3's; the reason is there). panda.yaml's 200 OMPL attempts are not used:
  # each attempt may plan for up to 1 s, which a suite of many blocked instances cannot afford.
  method_options:
    panda:
      nac: {exploration: 15}
      nac-shared: {exploration: 15}
methods:
  - ds-only
  - nac
  - nac-shared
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
  - modulation
  - modulation+cmaes
# The quick slice: every family and arm, one instance each, six methods, a cap of 300 trials.
# No OMPL method: their 1 s planning-time caps make a cell's record depend on the machine's
# speed (a slow or loaded machine plans less), and the quick slice checks determinism.
quick:
  suite: {instances: 1}
  methods: [ds-only, nac, cmaes, nlopt:LN_COBYLA, ipopt, modulation]
  runs: 1
  budget: {trials: 300}
