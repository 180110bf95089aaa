# tests for imitate::core (one file per unit)
