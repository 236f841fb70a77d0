# rotorsim_add_fmu(NAME <Name> SOURCES <binding sources...>
#                  [OBJECTS <object files shared between FMUs, e.g. $<TARGET_OBJECTS:lib>...>]
#                  [RESOURCES <files...>] [DOCUMENTATION <files...>]
#                  [XML <modelDescription.xml>] [OUTPUT_DIR <dir>] [GENERATED_XML])
#
# Builds the FMU <Name> (modelIdentifier = <Name>) from one binding and the generic export layer,
# and assembles build/fmus/<Name>.fmu:
#   modelDescription.xml           <- modelDescription/<Name>.xml
#   binaries/linux64/<Name>.so     <- the binding + export layer, dependencies linked statically
#   resources/...                  <- RESOURCES
#   documentation/...              <- DOCUMENTATION (index.html first)
# XML and OUTPUT_DIR default to modelDescription/<Name>.xml and build/fmus (tests override them).
# GENERATED_XML adds the target <Name>_mdgen that writes the XML from the binding (the binding
# then also defines fmu_documentation()); regenerate with `build/<Name>_mdgen > <xml>`.
# Before zipping, the build validates the XML against the FMI 2.0 schema and checks the binding's
# variable table against it (packaging/mdcheck.cpp), so binary and XML cannot drift.

set(ROTORSIM_PACKAGING_DIR ${CMAKE_CURRENT_LIST_DIR})

# The zip writer every FMU is packed with (packaging/fmu_zip.cpp).
add_executable(rotorsim_fmu_zip ${ROTORSIM_PACKAGING_DIR}/fmu_zip.cpp)
target_link_libraries(rotorsim_fmu_zip PRIVATE PkgConfig::LIBZIP)

# The checker's main (packaging/mdcheck.cpp) is the same for every FMU: compiled once, linked
# into each <Name>_mdcheck with that FMU's binding.
add_library(rotorsim_mdcheck_main OBJECT ${ROTORSIM_PACKAGING_DIR}/mdcheck.cpp)
target_link_libraries(rotorsim_mdcheck_main PRIVATE rotorsim_fmu_export rotorsim_modeldesc)

function(rotorsim_add_fmu)
  cmake_parse_arguments(FMU "GENERATED_XML" "NAME;XML;OUTPUT_DIR" "SOURCES;OBJECTS;RESOURCES;DOCUMENTATION" ${ARGN})
  if(NOT FMU_NAME OR NOT FMU_SOURCES)
    message(FATAL_ERROR "rotorsim_add_fmu: NAME and SOURCES are required")
  endif()
  set(name ${FMU_NAME})
  set(xml ${CMAKE_SOURCE_DIR}/modelDescription/${name}.xml)
  if(FMU_XML)
    set(xml ${FMU_XML})
  endif()
  set(out_dir ${ROTORSIM_FMU_DIR})
  if(FMU_OUTPUT_DIR)
    set(out_dir ${FMU_OUTPUT_DIR})
    file(MAKE_DIRECTORY ${out_dir})
  endif()
  if(NOT EXISTS ${xml})
    message(FATAL_ERROR "rotorsim_add_fmu(${name}): ${xml} does not exist")
  endif()

  # The binding, compiled once, linked into the .so and into its checker.
  add_library(${name}_binding OBJECT ${FMU_SOURCES})
  target_link_libraries(${name}_binding PUBLIC rotorsim_fmu_export)
  set_target_properties(${name}_binding PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

  # The shared library an importer dlopens: only fmi2* symbols exported (visibility + version
  # script), libstdc++/libgcc and SUNDIALS linked statically, nothing left undefined.
  add_library(${name} MODULE $<TARGET_OBJECTS:${name}_binding> ${FMU_OBJECTS} $<TARGET_OBJECTS:rotorsim_fmi2_entry>)
  target_link_libraries(${name} PRIVATE rotorsim_fmu_export)
  set_target_properties(${name} PROPERTIES
    PREFIX "" OUTPUT_NAME ${name} SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fmu_binaries)
  if(NOT ROTORSIM_ANY_SANITIZER)
    # Not in sanitizer builds: a static libstdc++ allocates its exception pool inside the .so,
    # and LeakSanitizer reports it as leaked once the importer dlcloses the FMU; and a private
    # copy hides from ThreadSanitizer the runtime calls it intercepts (__cxa_guard_*, the
    # static-initialization locks), so it would report races that are not there.
    target_link_options(${name} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
  target_link_options(${name} PRIVATE
    -Wl,--exclude-libs,ALL -Wl,-Bsymbolic ${ROTORSIM_NO_UNDEFINED}
    -Wl,--version-script=${ROTORSIM_PACKAGING_DIR}/fmi2_exports.map)
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${ROTORSIM_PACKAGING_DIR}/fmi2_exports.map)

  # Binding versus modelDescription.xml, and the XML against the standard's schema.
  add_executable(${name}_mdcheck $<TARGET_OBJECTS:rotorsim_mdcheck_main> $<TARGET_OBJECTS:${name}_binding> ${FMU_OBJECTS})
  target_link_libraries(${name}_mdcheck PRIVATE rotorsim_fmu_export rotorsim_modeldesc)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fmu_staging)
  set(stamp ${CMAKE_BINARY_DIR}/fmu_staging/${name}.checked)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${XMLLINT} --noout --nonet --schema ${ROTORSIM_FMI2_XSD} ${xml}
    COMMAND $<TARGET_FILE:${name}_mdcheck> ${xml}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${xml} ${name}_mdcheck
    COMMENT "Checking ${name}'s modelDescription.xml against the FMI 2.0 schema and the binding"
    VERBATIM)

  if(FMU_GENERATED_XML)
    add_executable(${name}_mdgen EXCLUDE_FROM_ALL ${ROTORSIM_PACKAGING_DIR}/mdgen.cpp $<TARGET_OBJECTS:${name}_binding> ${FMU_OBJECTS})
    target_link_libraries(${name}_mdgen PRIVATE rotorsim_fmu_export)
    set_target_properties(${name}_mdgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  endif()

  # Stage and zip.
  set(stage ${CMAKE_BINARY_DIR}/fmu_staging/${name})
  set(fmu ${out_dir}/${name}.fmu)
  set(copy_cmds)
  foreach(f ${FMU_RESOURCES})
    list(APPEND copy_cmds COMMAND ${CMAKE_COMMAND} -E copy ${f} ${stage}/resources/)
  endforeach()
  foreach(f ${FMU_DOCUMENTATION})
    list(APPEND copy_cmds COMMAND ${CMAKE_COMMAND} -E copy ${f} ${stage}/documentation/)
  endforeach()
  add_custom_command(OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/linux64 ${stage}/resources ${stage}/documentation
    COMMAND ${CMAKE_COMMAND} -E copy ${xml} ${stage}/modelDescription.xml
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${name}> ${stage}/binaries/linux64/${name}.so
    ${copy_cmds}
    COMMAND rotorsim_fmu_zip ${fmu} ${stage}
    DEPENDS ${stamp} ${name} ${xml} ${FMU_RESOURCES} ${FMU_DOCUMENTATION} rotorsim_fmu_zip
    COMMENT "Packaging ${name}.fmu"
    VERBATIM)
  add_custom_target(${name}_fmu ALL DEPENDS ${fmu})
  if(NOT FMU_OUTPUT_DIR)
    set_property(GLOBAL APPEND PROPERTY ROTORSIM_FMUS ${fmu})  # the product FMUs, for the tests
  endif()
endfunction()
