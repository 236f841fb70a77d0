rotorsim_add_fmu(NAME SycosPilot
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sycos_pilot_binding.cpp
  RESOURCES ${CMAKE_CURRENT_SOURCE_DIR}/resources/puma_20mps.linear
  DOCUMENTATION ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html
  GENERATED_XML)
