# tests for imitate::collision (one file per unit)
