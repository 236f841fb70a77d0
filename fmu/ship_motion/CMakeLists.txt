rotorsim_add_fmu(NAME ShipMotion
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ship_motion_binding.cpp
  DOCUMENTATION ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html)
