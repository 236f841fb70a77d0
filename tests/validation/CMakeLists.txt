# Validation against published data and the spec's (P) oracles (helicopter trim, linearisation,
# modes, trimmed start). One executable; long sweeps are thinned under the sanitizer build
# (ROTORSIM_SANITIZE), never the logic checks.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(validation_analysis ${sources})
target_link_libraries(validation_analysis PRIVATE rotorsim GTest::gtest_main)
if(ROTORSIM_SANITIZE)
  target_compile_definitions(validation_analysis PRIVATE ROTORSIM_SANITIZE=1)
endif()
gtest_discover_tests(validation_analysis TEST_PREFIX "validation." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The CLI writes the Bo105 trim plot with the flight test overlaid (gnuplot is a dependency).
if(TARGET rotorsim_cli)
  add_test(NAME validation.cli_bo105_trim_plot_against_flight_test
    COMMAND sh -c "rm -rf plots/bo105 && $<TARGET_FILE:rotorsim_cli> trim bo105 --speed-kt 0:120:5 --plot plots/bo105 --format csv > plots_bo105.csv && test -s plots/bo105/trim_controls.svg && grep -q 'flight test' plots/bo105/trim_controls.svg"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
