# Scenarios: each one an SSP 1.0 system, packaged with its FMUs into build/scenarios/<name>.ssp
# (packaging/rotorsim_ssp.cmake). Reference results for the regression tests are in reference/.
file(GLOB scenario_dirs LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${scenario_dirs})
  include(${f})
endforeach()
