# tests for imitate::adapt (one file per unit)
