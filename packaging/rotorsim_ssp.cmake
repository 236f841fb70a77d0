# rotorsim_add_ssp(NAME <name> FMUS <FMU names...> [RESOURCES <files...>])
#
# Assembles build/scenarios/<name>.ssp, a self-contained SSP 1.0 package: scenarios/<name>.ssd as
# SystemStructure.ssd at the root, each FMU of ours as resources/<FMU>.fmu, and RESOURCES (.ssv
# parameter sets) under resources/. The .ssd names its components "resources/<FMU>.fmu", as the
# standard asks of a package. The .ssd is validated against the SSP schema at build time.
set(ROTORSIM_SCENARIO_OUT ${CMAKE_BINARY_DIR}/scenarios)

function(rotorsim_add_ssp)
  cmake_parse_arguments(SSP "" "NAME" "FMUS;RESOURCES" ${ARGN})
  set(name ${SSP_NAME})
  set(ssd ${CMAKE_SOURCE_DIR}/scenarios/${name}.ssd)
  set(stage ${CMAKE_BINARY_DIR}/ssp_staging/${name})
  set(ssp ${ROTORSIM_SCENARIO_OUT}/${name}.ssp)
  file(MAKE_DIRECTORY ${ROTORSIM_SCENARIO_OUT})
  set(copy_cmds)
  set(deps ${ssd} rotorsim_fmu_zip)
  foreach(f ${SSP_FMUS})
    list(APPEND copy_cmds COMMAND ${CMAKE_COMMAND} -E copy ${ROTORSIM_FMU_DIR}/${f}.fmu ${stage}/resources/)
    list(APPEND deps ${f}_fmu ${ROTORSIM_FMU_DIR}/${f}.fmu)
  endforeach()
  foreach(f ${SSP_RESOURCES})
    list(APPEND copy_cmds COMMAND ${CMAKE_COMMAND} -E copy ${f} ${stage}/resources/)
    list(APPEND deps ${f})
  endforeach()
  add_custom_command(OUTPUT ${ssp}
    COMMAND ${XMLLINT} --noout --nonet --schema ${ROTORSIM_SSD_XSD} ${ssd}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/resources
    COMMAND ${CMAKE_COMMAND} -E copy ${ssd} ${stage}/SystemStructure.ssd
    ${copy_cmds}
    COMMAND rotorsim_fmu_zip ${ssp} ${stage}
    DEPENDS ${deps}
    COMMENT "Packaging scenario ${name}.ssp"
    VERBATIM)
  add_custom_target(${name}_ssp ALL DEPENDS ${ssp})
  set_property(GLOBAL APPEND PROPERTY ROTORSIM_SCENARIOS ${name})
endfunction()
