rotorsim_add_fmu(NAME Puma
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/puma_binding.cpp ${CMAKE_SOURCE_DIR}/fmu/helicopter/helicopter_variables.cpp
  RESOURCES ${CMAKE_SOURCE_DIR}/src/vehicle/data/puma.toml
  DOCUMENTATION ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html
  GENERATED_XML)
target_include_directories(Puma_binding PRIVATE ${CMAKE_SOURCE_DIR}/fmu/helicopter)
