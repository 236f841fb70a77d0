rotorsim_add_fmu(NAME Imu
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/imu_binding.cpp
  DOCUMENTATION ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html)
