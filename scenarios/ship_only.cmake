# The frigate alone in sea state 4: ShipMotion.fmu with parameters from ship_only.ssv.
rotorsim_add_ssp(NAME ship_only FMUS ShipMotion RESOURCES ${CMAKE_CURRENT_LIST_DIR}/ship_only.ssv)
