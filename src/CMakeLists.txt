# librotorsim: physics and analysis, no FMI, no zip, no CLI parsing (DESIGN.md).
# Every .cpp below src/ (except the CLI) belongs to the library.
file(GLOB_RECURSE ROTORSIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ROTORSIM_SOURCES EXCLUDE REGEX "/cli/")
add_library(rotorsim STATIC ${ROTORSIM_SOURCES})
target_include_directories(rotorsim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotorsim PUBLIC Eigen3::Eigen rotorsim_sundials rotorsim_toml)
# The blade-element inner loop (issue 17) vectorises only when GCC may use the vector square root
# and blends: neither flag changes a computed value (rotorsim never reads errno or the FP exception
# flags). Contraction fuses multiply-adds in its FMA clone (round-off only, see
# rotor/blade_element_sums.hpp). `#pragma GCC optimize` does not apply -fno-math-errno, hence the
# file property.
set(ROTORSIM_VECTOR_LOOP_FLAGS -fno-math-errno -fno-trapping-math -ffp-contract=fast)
# No precompiled header there: GCC refuses one made without these flags (-Winvalid-pch).
set_source_files_properties(rotor/blade_element_sums.cpp PROPERTIES COMPILE_OPTIONS "${ROTORSIM_VECTOR_LOOP_FLAGS}"
                            SKIP_PRECOMPILE_HEADERS ON)
# Linked into FMUs: keep every symbol hidden so only fmi2* leave a .so.
set_target_properties(rotorsim PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rotorsim_precompile(rotorsim library)

# The vehicle data files (src/vehicle/data/*.toml) are compiled into the library, so a model's
# defaults (and an FMU's start values) do not depend on finding a file at run time; FMUs also
# ship them in resources/ for users to read or override.
file(GLOB ROTORSIM_VEHICLE_DATA CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/data/*.toml)
set(ROTORSIM_BUILTIN_DATA_CPP ${CMAKE_BINARY_DIR}/generated/builtin_vehicle_data.cpp)
add_custom_command(OUTPUT ${ROTORSIM_BUILTIN_DATA_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ROTORSIM_BUILTIN_DATA_CPP} "-DINPUTS=${ROTORSIM_VEHICLE_DATA}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/embed_vehicle_data.cmake
  DEPENDS ${ROTORSIM_VEHICLE_DATA} ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/embed_vehicle_data.cmake
  COMMENT "Embedding vehicle data files"
  VERBATIM)
target_sources(rotorsim PRIVATE ${ROTORSIM_BUILTIN_DATA_CPP})

# The rotorsim command-line tool (trim, linearise, modes, pilot-model, pilot-loop): src/cli, not part of the library.
if(ROTORSIM_BUILD_CLI)
  file(GLOB ROTORSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(rotorsim_cli ${ROTORSIM_CLI_SOURCES})
  target_link_libraries(rotorsim_cli PRIVATE rotorsim CLI11::CLI11 fmt::fmt)
  set_target_properties(rotorsim_cli PROPERTIES OUTPUT_NAME rotorsim RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  rotorsim_precompile(rotorsim_cli cli)
endif()
