# tests for unit/system: Jacobians against finite differences of the
# residual, mass matrix against the closed-form sector inertia, F = 0 at the
# equilibrium, the map and a time-dependent load
tpjb_test(test_system SOURCES test_system.c LABELS unit)
