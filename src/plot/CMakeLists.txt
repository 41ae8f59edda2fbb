# plot: the PLplot figures of a results folder (pads, coefficients,
# rotor, sweeps) and the HTML report.
tpjb_module(plot SOURCES plot.c rotor_plot.c report.c DEPS tpjb_output)
if(PLPLOT_FOUND)
  target_compile_definitions(tpjb_plot PRIVATE TPJB_HAVE_PLPLOT=1)
  target_link_libraries(tpjb_plot PUBLIC PkgConfig::PLPLOT)
endif()
