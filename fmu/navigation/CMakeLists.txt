rotorsim_add_fmu(NAME Navigation
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/navigation_binding.cpp
  DOCUMENTATION ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html)
