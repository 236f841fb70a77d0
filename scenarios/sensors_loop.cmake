# The HIL paper's sensor loop on a moving source: ShipMotion -> Gps -> Navigation (sensors_loop.ssd).
rotorsim_add_ssp(NAME sensors_loop FMUS ShipMotion Gps Navigation
  RESOURCES ${CMAKE_CURRENT_LIST_DIR}/sensors_loop_ship.ssv ${CMAKE_CURRENT_LIST_DIR}/sensors_loop_gps.ssv)
