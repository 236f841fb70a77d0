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
# A unity build compiles this program as one translation unit (tests/CMakeLists.txt): a
# precompiled header would be parsed once to save parsing once.
if(NOT ROTORSIM_TEST_UNITY_BUILD)
  rotorsim_precompile(validation_analysis gtest_eigen)
endif()

# The CLI writes the Bo105 trim plot with the flight test overlaid (gnuplot is a dependency).
if(TARGET rotorsim_cli)
  add_test(NAME validation.cli_bo105_trim_plot_against_flight_test
    COMMAND sh -c "rm -rf plots/bo105 && $<TARGET_FILE:rotorsim_cli> trim bo105 --speed-kt 0:120:5 --plot plots/bo105 --format csv > plots_bo105.csv && test -s plots/bo105/trim_controls.svg && grep -q 'flight test' plots/bo105/trim_controls.svg"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

# Any vehicle from the command line (issue 10): a data file by path, swept 0-40 m/s, every point
# converged (exit status 0, five rows of 'yes').
if(TARGET rotorsim_cli)
  add_test(NAME validation.cli_trims_a_vehicle_data_file_by_path
    COMMAND sh -c "$<TARGET_FILE:rotorsim_cli> trim ${CMAKE_SOURCE_DIR}/src/vehicle/data/coaxial.toml --speed 0:40:10 > coaxial_trim.txt && test $(grep -c '  yes ' coaxial_trim.txt) -eq 5"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # A single point that fails from a cold start (the Puma sideward at 30 m/s) continues from hover
  # by itself, says so, and reaches the trim the sweep 0:30:5 reaches (controls, attitude).
  add_test(NAME validation.cli_cold_trim_failure_continues_from_hover
    COMMAND sh -c "$<TARGET_FILE:rotorsim_cli> trim puma --chi 90 --speed 30 > sideward.txt && grep -q 'converged by continuation in speed from hover' sideward.txt && $<TARGET_FILE:rotorsim_cli> trim puma --chi 90 --speed 30 --format csv | tail -1 | cut -d, -f1-14 > point.csv && $<TARGET_FILE:rotorsim_cli> trim puma --chi 90 --speed 0:30:5 --format csv 2>/dev/null | tail -1 | cut -d, -f1-14 > sweep.csv && cmp point.csv sweep.csv"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # A bad data file: exit status 1 and one line naming the file, the key and the problem.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_vehicle.toml "name = \"bad\"\n[mass]\nmass = 1.0\nixx = 1.0\niyy = 1.0\nizz = 1.0\nixz = 0.0\ncg = [0.0, 0.0, 0.0]\n[[component]]\nname = \"r\"\nkind = \"warp_drive\"\n")
  add_test(NAME validation.cli_refuses_a_bad_vehicle_file_in_one_line
    COMMAND sh -c "! $<TARGET_FILE:rotorsim_cli> trim ${CMAKE_CURRENT_BINARY_DIR}/bad_vehicle.toml 2> bad.txt; test $(wc -l < bad.txt) -eq 1 && grep -q 'bad_vehicle.toml: component\\[0\\].kind: unknown component kind .warp_drive.' bad.txt"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

# The parameter-uncertainty study (rotorsim uncertainty, ducted-fan paper §6.5) on the coaxial at
# hover and 10 m/s: the plots and the clouds' CSV are written (50 sets x 5 cases, every nominal
# pole of both speeds), and a second run with the same seed writes the same clouds.
if(TARGET rotorsim_cli)
  add_test(NAME validation.cli_uncertainty_writes_the_pole_clouds_repeatably
    COMMAND sh -c "rm -rf plots/uncertainty && $<TARGET_FILE:rotorsim_cli> uncertainty coaxial --speed 0,10 --sets 50 --seed 3 --plot plots/uncertainty --format csv > uncertainty.csv && test -s plots/uncertainty/uncertainty_V0.svg && test -s plots/uncertainty/uncertainty_V10.svg && head -1 plots/uncertainty/uncertainty_clouds.csv | grep -q '^speed_mps,case,set,real,imag,mode' && test $(grep -c '^10,A3,49,' plots/uncertainty/uncertainty_clouds.csv) -ge 5 && test $(grep -c '^0,nominal,' plots/uncertainty/uncertainty_clouds.csv) -ge 5 && test $(grep -c ',A4,A4,' uncertainty.csv) -ge 10 && $<TARGET_FILE:rotorsim_cli> uncertainty coaxial --speed 0,10 --sets 50 --seed 3 --plot plots/uncertainty_again > /dev/null && cmp plots/uncertainty/uncertainty_clouds.csv plots/uncertainty_again/uncertainty_clouds.csv"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # Bad options: one line naming the option, exit status 1.
  add_test(NAME validation.cli_uncertainty_refuses_a_fraction_outside_0_1
    COMMAND sh -c "$<TARGET_FILE:rotorsim_cli> uncertainty coaxial --fraction 1.5 2> unc_bad.txt; test $? -eq 1 && test $(wc -l < unc_bad.txt) -eq 1 && grep -q -- '--fraction: must be in (0, 1]' unc_bad.txt"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
