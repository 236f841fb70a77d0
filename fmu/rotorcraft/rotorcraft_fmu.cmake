# rotorsim_add_vehicle_fmu(NAME <Name> VEHICLE <data file name> GUID <{guid}> DESCRIPTION <text>
#                          DOCUMENTATION <index.html ...>)
# A vehicle FMU is its data file (src/vehicle/data/<vehicle>.toml) plus this one call: the generic
# rotorcraft binding (fmu/rotorcraft) is instantiated for it, modelDescription/<Name>.xml is
# generated from the binding (target <Name>_mdgen) and checked against it as for every FMU.
# The binding's variable table is the same code for every vehicle (names and value references of
# a vehicle's own controls and outputs come from its data file at run time): compiled once and
# linked into each vehicle FMU (issue 17: it was compiled once per vehicle, 15 CPU-s each).
add_library(rotorsim_rotorcraft_variables OBJECT ${CMAKE_CURRENT_LIST_DIR}/rotorcraft_variables.cpp)
target_link_libraries(rotorsim_rotorcraft_variables PUBLIC rotorsim_fmu_export)
target_include_directories(rotorsim_rotorcraft_variables PUBLIC ${CMAKE_CURRENT_LIST_DIR})
set_target_properties(rotorsim_rotorcraft_variables PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

function(rotorsim_add_vehicle_fmu)
  cmake_parse_arguments(V "" "NAME;VEHICLE;GUID;DESCRIPTION" "DOCUMENTATION" ${ARGN})
  set(FMU_NAME ${V_NAME})
  set(FMU_VEHICLE ${V_VEHICLE})
  set(FMU_GUID ${V_GUID})
  set(FMU_DESCRIPTION ${V_DESCRIPTION})
  set(binding ${CMAKE_BINARY_DIR}/generated/${V_NAME}_binding.cpp)
  configure_file(${CMAKE_SOURCE_DIR}/fmu/rotorcraft/rotorcraft_binding.cpp.in ${binding} @ONLY)
  rotorsim_add_fmu(NAME ${V_NAME}
    SOURCES ${binding}
    OBJECTS $<TARGET_OBJECTS:rotorsim_rotorcraft_variables>
    RESOURCES ${CMAKE_SOURCE_DIR}/src/vehicle/data/${V_VEHICLE}.toml
    DOCUMENTATION ${V_DOCUMENTATION}
    GENERATED_XML)
  target_include_directories(${V_NAME}_binding PRIVATE ${CMAKE_SOURCE_DIR}/fmu/rotorcraft)
endfunction()
