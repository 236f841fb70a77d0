# Test suite: unit/ (per src module), fmu/ (through the C ABI with dlopen, as a foreign tool),
# master/, scenarios/ (co-simulation regression), validation/ (published data), regression/
# (pre-refactor references of issue 10); bench/.
set(ROTORSIM_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# ROTORSIM_TEST_OPTIMIZATION (tests/run.sh: -O1 in the Release stage): the optimisation flag of
# the test programs' own files only. What they test (librotorsim, the FMUs, the master, the CLI)
# keeps the build type's flags; a test file's speed does not change what it checks (no
# -ffast-math anywhere: the optimisation level changes no floating-point result), and -O3 of
# GoogleTest's macros and the tests' Eigen expressions is a quarter of their compile time.
# The benchmarks keep the build type's flags (they measure).
set(ROTORSIM_TEST_OPTIMIZATION "" CACHE STRING "Optimisation flag of the test files, e.g. -O1 (empty: the build type's)")
get_directory_property(rotorsim_options_before_tests COMPILE_OPTIONS)
if(ROTORSIM_TEST_OPTIMIZATION)
  add_compile_options(${ROTORSIM_TEST_OPTIMIZATION})
endif()
# Unity builds of the test programs (issue 17: CI time): each program's files are compiled together
# as one translation unit (batches of 16), so GoogleTest's and Eigen's headers (even precompiled) and
# their instantiations are processed once per program instead of once per file (measured from
# clean: the Release stage's test files 190 -> 106 CPU-s, the sanitizer stage's 215 -> 138). Nothing changes in
# what the tests check; a test file must not clash with its batch-mates (no two files of one
# program with the same name at namespace scope, anonymous namespaces included).
# ROTORSIM_TEST_UNITY_BUILD=OFF compiles them one by one (to find such a clash's file, say).
option(ROTORSIM_TEST_UNITY_BUILD "Compile each test program's files in batches (CMake unity build)" ON)
set(CMAKE_UNITY_BUILD ${ROTORSIM_TEST_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)  # every program here in one batch (the largest has 12 files)
# gcc takes the files a unity source includes for headers, and warns that a test class derived from
# a fixture in the file's anonymous namespace would break the one-definition rule there
# (-Wsubobject-linkage). The anonymous namespace is then the unity source's, one translation unit as
# a file alone is, so the rule is not at risk.
if(ROTORSIM_TEST_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-subobject-linkage)
endif()
# Headers shared by the test files of several folders (test_angles.hpp).
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
# The FMU loader of the C-ABI tests (fmu/fmu_loader.cpp), compiled once for fmu/, scenarios/ and
# regression/.
add_library(rotorsim_test_fmu_loader STATIC fmu/fmu_loader.cpp)
target_include_directories(rotorsim_test_fmu_loader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fmu)
target_link_libraries(rotorsim_test_fmu_loader PUBLIC rotorsim_modeldesc rotorsim_fmi2_headers
  PRIVATE PkgConfig::LIBZIP ${CMAKE_DL_LIBS})
foreach(sub unit fmu master scenarios validation regression)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
set_directory_properties(PROPERTIES COMPILE_OPTIONS "${rotorsim_options_before_tests}")
set(CMAKE_UNITY_BUILD OFF)  # the benchmarks: one file each
if(ROTORSIM_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
