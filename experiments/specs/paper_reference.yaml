# The paper's numbers that `imitate report` sets beside ours (report.md, "Paper's reference").
# Built into the library at build time (the report works from any directory) and installed
# beside the default spec. Every key is required; counts of trials are per run.
conference:                       # Guenter, Hersch, Calinon, Billard, IROS 2007 (this repository)
  title: Conference version
  venue: the paper in this repository
  starts: 23                      # start positions on a vertical line, 1 = lowest
  runs: 12                        # runs per start
  trial_cap: 10000                # trials per run before it counts as failed
  typical_trials_to_success: 750  # Fig. 5: "about 750"
  ds_alone_succeeds_from: 17      # the DS alone succeeds from this start upwards
  hardest_starts: the middle ones (text; Fig. 6's caption says the lower ones)
  starts_with_a_failing_run: every start   # Fig. 8: some run fails within the cap
journal:                          # the journal version, Advanced Robotics 2007
  title: Journal version
  venue: Advanced Robotics 2007
  runs: 22
  trial_cap: 100000
  trials_to_first_success: 330    # "about 330"
  trials_to_convergence: 1370
  mean_trials_ds_rl: 1253         # DS + RL
  mean_trials_rl_without_ds: 3495 # RL alone
  ratio_without_to_with_ds: 2.8   # as the paper rounds 3495 / 1253
