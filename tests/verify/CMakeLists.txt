# Verification against analytic limits, published tables and symmetries.
tpjb_test(verify_raimondi_boyd SOURCES verify_raimondi_boyd.c LABELS verify DEPS tpjb_bearing)
tpjb_test(verify_limits SOURCES verify_limits.c LABELS verify DEPS tpjb_bearing)
tpjb_test(verify_symmetry SOURCES verify_symmetry.c LABELS verify DEPS tpjb_bearing)
tpjb_test(verify_robustness SOURCES verify_robustness.c LABELS verify DEPS tpjb_bearing)
tpjb_test(verify_dyncoef_fd SOURCES verify_dyncoef_fd.c LABELS verify)
tpjb_test(verify_thd SOURCES verify_thd.c LABELS verify)
tpjb_test(verify_supply_plant SOURCES verify_supply_plant.c LABELS verify)
tpjb_test(verify_thd_lifting SOURCES verify_thd_lifting.c LABELS verify)
tpjb_test(verify_friction SOURCES verify_friction.c LABELS verify)
tpjb_test(verify_dyncoef_short SOURCES verify_dyncoef_short.c LABELS verify DEPS tpjb_dyncoef)
tpjb_test(verify_dyncoef_table SOURCES verify_dyncoef_table.c LABELS verify DEPS tpjb_dyncoef)
tpjb_test(verify_dyncoef_whirl SOURCES verify_dyncoef_whirl.c LABELS verify)
tpjb_test(verify_dyncoef_tilting SOURCES verify_dyncoef_tilting.c LABELS verify)
tpjb_test(verify_dyncoef_speeds SOURCES verify_dyncoef_speeds.c LABELS verify)
tpjb_test(verify_flexure SOURCES verify_flexure.c LABELS verify DEPS tpjb_dyncoef)
tpjb_test(verify_tehd SOURCES verify_tehd.c LABELS verify slow)
tpjb_test(verify_tehd_film SOURCES verify_tehd_film.c LABELS verify slow)
tpjb_test(verify_tehd_support SOURCES verify_tehd_support.c LABELS verify)
tpjb_test(verify_rotor_beam SOURCES verify_rotor_beam.c LABELS verify DEPS tpjb_rotor)
tpjb_test(verify_thermal_bow SOURCES verify_thermal_bow.c LABELS verify DEPS tpjb_rotor)
tpjb_test(verify_rotor_gyro SOURCES verify_rotor_gyro.c LABELS verify DEPS tpjb_rotor)
tpjb_test(verify_rotor_jeffcott SOURCES verify_rotor_jeffcott.c LABELS verify DEPS tpjb_rotor)
tpjb_test(verify_rotor_mesh SOURCES verify_rotor_mesh.c LABELS verify)
tpjb_test(verify_random_cases SOURCES verify_random_cases.c LABELS verify DEPS tpjb_bearing)
tpjb_test(verify_jfo SOURCES verify_jfo.c LABELS verify)
tpjb_test(verify_transient_rigid SOURCES verify_transient_rigid.c LABELS verify DEPS tpjb tpjb_lapacke)
tpjb_test(verify_jfo_transient SOURCES verify_jfo_transient.c LABELS verify)
tpjb_test(verify_transient_whirl SOURCES verify_transient_whirl.c LABELS verify DEPS tpjb tpjb_lapacke)
tpjb_test(verify_transient_contact SOURCES verify_transient_contact.c LABELS verify DEPS tpjb tpjb_lapacke)
tpjb_test(verify_transient_jfo SOURCES verify_transient_jfo.c LABELS verify DEPS tpjb tpjb_lapacke)
# the JFO transient released off equilibrium against the linear analysis
tpjb_test(verify_transient_jfo_linear SOURCES verify_transient_jfo_linear.c LABELS verify DEPS tpjb tpjb_lapacke)
tpjb_test(verify_transient_convergence SOURCES verify_transient_convergence.c LABELS verify DEPS tpjb tpjb_lapacke)
tpjb_test(verify_transient_energy SOURCES verify_transient_energy.c LABELS verify DEPS tpjb tpjb_lapacke)
tpjb_test(verify_transient_unbalance SOURCES verify_transient_unbalance.c LABELS verify DEPS tpjb tpjb_lapacke)
tpjb_test(verify_transient_rotor SOURCES verify_transient_rotor.c LABELS verify DEPS tpjb)
# `verify_transient_rotor full`: the full model (no reduction) against the
# unbalance response, about 80-440 wall s per simulated s (transient.md):
# run by hand, as `verify_rotor_mesh full`.
tpjb_test(verify_transient_speed SOURCES verify_transient_speed.c LABELS verify DEPS tpjb tpjb_lapacke)
tpjb_test(verify_transient_rotor_modes SOURCES verify_transient_rotor_modes.c LABELS verify DEPS tpjb tpjb_lapacke)
tpjb_test(verify_transient_forces SOURCES verify_transient_forces.c LABELS verify DEPS tpjb tpjb_lapacke)
tpjb_test(verify_transient_jacobian SOURCES verify_transient_jacobian.c LABELS verify DEPS tpjb)
tpjb_test(verify_transient_expansion SOURCES verify_transient_expansion.c LABELS verify DEPS tpjb)
tpjb_test(verify_transient_expramp SOURCES verify_transient_expramp.c LABELS verify DEPS tpjb)
# the output samples from the film expansion against exact films (T17 "Samples")
tpjb_test(verify_transient_samples SOURCES verify_transient_samples.c LABELS verify DEPS tpjb)
tpjb_test(verify_level1 SOURCES verify_level1.c LABELS verify)
tpjb_test(verify_turbulence SOURCES verify_turbulence.c LABELS verify)
tpjb_test(verify_turbulence_skip SOURCES verify_turbulence_skip.c LABELS verify)
# the transition's temperature trend (rise, fall through the band, rise)
tpjb_test(verify_turbulence_transition SOURCES verify_turbulence_transition.c LABELS verify)
# the thermal transient of florence-five-pad-tehd from cold, 30 min: settles
# at the static TEHD solution, energy balance at every step
tpjb_test(verify_thermal_transient SOURCES verify_thermal_transient.c LABELS verify slow DEPS tpjb tpjb_lapacke)
# the thermal transient of a rotor case: two identical TEHD bearings under a
# symmetric shaft (equal histories, the bearing case at W/2, the static TEHD
# solution, energy balance), three THD bearings (R17: the static solution)
tpjb_test(verify_thermal_rotor SOURCES verify_thermal_rotor.c LABELS verify slow DEPS tpjb tpjb_lapacke)
tpjb_test(verify_feed SOURCES verify_feed.c LABELS verify)
tpjb_test(verify_starvation SOURCES verify_starvation.c LABELS verify)
# the rotating journal (Morton): no unbalance = the lumped journal; the
# transient's journal dT and phase against the frequency-domain estimate
tpjb_test(verify_morton SOURCES verify_morton.c LABELS verify slow DEPS tpjb tpjb_lapacke)
tpjb_test(verify_morton_loop SOURCES verify_morton_loop.c LABELS verify long DEPS tpjb)
# the Morton loop closed in time on a rotor case (morton.md M10-M12): feedback
# off against M5 on the unbalance orbit, |lambda| 0.5 against M8, an unstable
# speed against M9's single-mode rate; the verdict's fit
tpjb_test(verify_morton_time SOURCES verify_morton_time.c LABELS verify slow DEPS tpjb)
set_tests_properties(verify_morton_time PROPERTIES TIMEOUT 1500)
# the loop's state between steps (segments, --resume): saved, restored on a
# new rotor, the next step bit for bit; from rest it differs; the same for a
# bearing case's rotating journal on a new bearing
tpjb_test(verify_morton_state SOURCES verify_morton_state.c LABELS verify DEPS tpjb)
tpjb_test(verify_transient_plant SOURCES verify_transient_plant.c LABELS verify DEPS tpjb_transient tpjb_input tpjb_sundials)
# the expansion's blend in time (T17b): the smooth step and the chain's weights
tpjb_test(verify_transient_blend SOURCES verify_transient_blend.c LABELS unit verify DEPS tpjb_transient tpjb_sundials m)
tpjb_test(verify_transient_pad_elastic SOURCES verify_transient_pad_elastic.c LABELS verify DEPS tpjb_transient tpjb_input tpjb_sundials tpjb_lapacke)
tpjb_test(verify_transient_pad_dynamic SOURCES verify_transient_pad_dynamic.c LABELS verify DEPS tpjb_transient tpjb_input tpjb_sundials tpjb_lapacke)
# T18 with the supply plant (supply.md §6): the whole Jacobian, a header step
tpjb_test(verify_transient_pad_plant SOURCES verify_transient_pad_plant.c LABELS verify DEPS tpjb_transient tpjb_input tpjb_sundials)
