rotorsim_add_fmu(NAME Gps
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gps_binding.cpp
  DOCUMENTATION ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html)
