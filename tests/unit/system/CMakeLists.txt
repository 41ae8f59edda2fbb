# tests for unit/system: Jacobians against finite differences of the
# residual, mass matrix against the closed-form sector inertia, F = 0 at the
# equilibrium, the map and a time-dependent load
tpjb_test(test_system SOURCES test_system.c LABELS unit)
tpjb_test(test_speed_derivative SOURCES test_speed_derivative.c LABELS unit)
