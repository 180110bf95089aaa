# tests for imitate::baselines (one file per unit)
