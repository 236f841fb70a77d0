# Refactor regression (issue 10): references of the Puma and Bo105 trim tables, linear models,
# FMU interface and a 10 s FMU run, stored from the code before the component-library refactor
# (references/), and the test that the current code reproduces them to 1e-12 relative.
# regression_cases.cpp is the only file that knows the model's API (adapt it after the refactor);
# regression_dump writes the references and is NOT run by ctest.
add_library(rotorsim_regression_cases STATIC
  regression_cases.cpp regression_series.cpp)
target_include_directories(rotorsim_regression_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/fmu)
target_link_libraries(rotorsim_regression_cases PUBLIC rotorsim_test_fmu_loader rotorsim rotorsim_modeldesc rotorsim_fmi2_headers
                      PkgConfig::LIBZIP ${CMAKE_DL_LIBS})
target_compile_definitions(rotorsim_regression_cases PRIVATE ROTORSIM_FMU_DIR="${ROTORSIM_FMU_DIR}")
# The cases load the built FMUs (as tests/fmu does).
add_dependencies(rotorsim_regression_cases Puma_fmu Bo105_fmu)

set(regression_defs
  ROTORSIM_REGRESSION_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/references"
  ROTORSIM_REGRESSION_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual"
  ROTORSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  ROTORSIM_BUILD_TYPE="${CMAKE_BUILD_TYPE}$<$<BOOL:${ROTORSIM_ANY_SANITIZER}>:+sanitizers>")

add_executable(regression_dump regression_dump.cpp)
target_link_libraries(regression_dump PRIVATE rotorsim_regression_cases)
target_compile_definitions(regression_dump PRIVATE ${regression_defs})

add_executable(regression_test regression_test.cpp)
target_link_libraries(regression_test PRIVATE rotorsim_regression_cases GTest::gtest_main)
target_compile_definitions(regression_test PRIVATE ${regression_defs})
gtest_discover_tests(regression_test TEST_PREFIX "regression." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
