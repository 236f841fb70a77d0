cmake_minimum_required(VERSION 3.25)
project(rotorsim VERSION 0.1.0 LANGUAGES C CXX)

# rotorsim: rotorcraft flight-dynamics models as FMI 2.0 co-simulation FMUs, and a master.
# Architecture: ../shared/DESIGN.md (physics in src/, FMI export in fmu/, importer in master/).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROTORSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROTORSIM_BUILD_TESTS "Build the test suite" ON)
option(ROTORSIM_BUILD_BENCH "Build the benchmarks" ON)
# OFF only in the sanitizer stage of tests/run.sh (the reason is given there).
option(ROTORSIM_BUILD_CLI "Build the rotorsim command-line tool (src/cli) and its tests" ON)

add_compile_options(-Wall -Wextra)

# libFuzzer targets of the parsers of untrusted input (README.md, "Fuzzing"):
# with clang, builds ONLY the fuzz targets and the libraries they need, nothing else.
option(ROTORSIM_FUZZ "Build only the libFuzzer targets (tests/fuzz; needs CMAKE_CXX_COMPILER=clang++)" OFF)
if(ROTORSIM_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
set(ROTORSIM_SANITIZE_WITH_FUZZ OFF)
if(ROTORSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # With clang (tests/run.sh's sanitizer stage) the same build also makes the libFuzzer
    # targets (tests/fuzz) from its own libraries: the parsers are compiled once for the
    # sanitizer tests and the fuzz stage (issue 17: CI time).
    option(ROTORSIM_SANITIZE_FUZZ_TARGETS "With clang, also build the fuzz targets in the sanitizer build" ON)
    set(ROTORSIM_SANITIZE_WITH_FUZZ ${ROTORSIM_SANITIZE_FUZZ_TARGETS})
  endif()
endif()
# Shared objects (the FMUs, the master's test FMUs) are linked with nothing left undefined: an
# importer must be able to dlopen them anywhere. Except with clang's sanitizers: clang links the
# sanitizer runtime into executables only (statically, its interface exported to what they load),
# so an instrumented shared object leaves the __asan_*/__ubsan_* references for the program that
# loads it; the Release build keeps checking the rule for what ships.
set(ROTORSIM_NO_UNDEFINED -Wl,--no-undefined)
if(ROTORSIM_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(ROTORSIM_NO_UNDEFINED)
endif()
# Any sanitizer build: ROTORSIM_SANITIZE, or sanitizer flags given directly (the local
# ThreadSanitizer build of README.md). FMUs then link the shared C++ runtime, and tests that
# check the release packaging or run long take their sanitizer branch.
set(ROTORSIM_ANY_SANITIZER OFF)
if(ROTORSIM_SANITIZE OR CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set(ROTORSIM_ANY_SANITIZER ON)
endif()

# ---- dependencies (Debian packages; see README) ------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(LibXml2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)  # rotorsim-master's .mat results
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# toml++ (vehicle data files), used header-only so nothing of it is linked into an FMU.
find_path(TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h REQUIRED)
add_library(rotorsim_toml INTERFACE)
target_include_directories(rotorsim_toml SYSTEM INTERFACE ${TOMLPLUSPLUS_INCLUDE_DIR})
target_compile_definitions(rotorsim_toml INTERFACE TOML_HEADER_ONLY=1 TOML_EXCEPTIONS=1)

# SUNDIALS: the FMUs link the static archives (an FMU must run where SUNDIALS is not installed);
# Debian builds them position-independent, so they link into a shared object.
find_library(SUNDIALS_CVODE_A NAMES libsundials_cvode.a REQUIRED)
find_library(SUNDIALS_NVECSERIAL_A NAMES libsundials_nvecserial.a REQUIRED)
find_library(SUNDIALS_SUNMATDENSE_A NAMES libsundials_sunmatrixdense.a REQUIRED)
find_library(SUNDIALS_SUNLSDENSE_A NAMES libsundials_sunlinsoldense.a REQUIRED)
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
add_library(rotorsim_sundials INTERFACE)
target_include_directories(rotorsim_sundials SYSTEM INTERFACE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(rotorsim_sundials INTERFACE
  ${SUNDIALS_CVODE_A} ${SUNDIALS_SUNLSDENSE_A} ${SUNDIALS_SUNMATDENSE_A} ${SUNDIALS_NVECSERIAL_A} m)

find_program(XMLLINT xmllint REQUIRED)

# Standard schemas shipped with the project (unchanged, BSD-2): used by tests and the master.
set(ROTORSIM_FMI2_XSD ${CMAKE_SOURCE_DIR}/master/schemas/fmi2/fmi2ModelDescription.xsd)
set(ROTORSIM_SSD_XSD ${CMAKE_SOURCE_DIR}/master/schemas/ssp1/SystemStructureDescription.xsd)
set(ROTORSIM_SSV_XSD ${CMAKE_SOURCE_DIR}/master/schemas/ssp1/SystemStructureParameterValues.xsd)

set(ROTORSIM_FMU_DIR ${CMAKE_BINARY_DIR}/fmus)
file(MAKE_DIRECTORY ${ROTORSIM_FMU_DIR})

include(cmake/precompiled_headers.cmake)
include(packaging/rotorsim_fmu.cmake)
include(packaging/rotorsim_ssp.cmake)

add_subdirectory(src)
add_subdirectory(fmu)
add_subdirectory(master)
add_subdirectory(scenarios)
if(ROTORSIM_SANITIZE_WITH_FUZZ)
  # libFuzzer's coverage instrumentation on what the fuzz targets parse, as the standalone fuzz
  # build has it: the master's libraries, and librotorsim's vehicle data reader with the assembly
  # and the components that validate what it read (tests/fuzz/CMakeLists.txt, rotorsim_fuzz_vehicle).
  # Not on the numerics (rotor, airframe, math, ODE, analysis): the fuzz targets only construct
  # models there, and the comparison callbacks in their inner loops would slow every sanitizer test.
  foreach(t rotorsim_modeldesc rotorsim_master_core)
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  file(GLOB ROTORSIM_COMPONENT_SOURCES ${CMAKE_SOURCE_DIR}/src/vehicle/components/*.cpp)
  set(ROTORSIM_READER_SOURCES
    ${CMAKE_SOURCE_DIR}/src/vehicle/data_table.cpp
    ${CMAKE_SOURCE_DIR}/src/vehicle/toml_shield.cpp
    ${CMAKE_SOURCE_DIR}/src/vehicle/rotorcraft_configuration.cpp
    ${CMAKE_SOURCE_DIR}/src/vehicle/component_kinds.cpp
    ${CMAKE_SOURCE_DIR}/src/vehicle/rotorcraft_model.cpp
    ${ROTORSIM_COMPONENT_SOURCES})
  # Without librotorsim's precompiled header: clang refuses one built without the instrumentation.
  set_source_files_properties(${ROTORSIM_READER_SOURCES} DIRECTORY ${CMAKE_SOURCE_DIR}/src
    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link SKIP_PRECOMPILE_HEADERS ON)
  add_subdirectory(tests/fuzz)
endif()

if(ROTORSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
