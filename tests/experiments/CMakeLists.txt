# tests for imitate::experiments (one file per unit)
