rotorsim_add_fmu(NAME Bo105
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bo105_binding.cpp ${CMAKE_SOURCE_DIR}/fmu/helicopter/helicopter_variables.cpp
  RESOURCES ${CMAKE_SOURCE_DIR}/src/vehicle/data/bo105.toml
  DOCUMENTATION ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html
  GENERATED_XML)
target_include_directories(Bo105_binding PRIVATE ${CMAKE_SOURCE_DIR}/fmu/helicopter)
