rotorsim_add_fmu(NAME Actuators
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/actuators_binding.cpp
  DOCUMENTATION ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html)
