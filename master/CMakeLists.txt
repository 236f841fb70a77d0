# rotorsim-master: imports any FMI 2.0 co-simulation FMU (ours or anyone's) and runs single FMUs
# or SSP 1.0 systems. It must never link librotorsim ("the master knows nothing of physics").

# The modelDescription parser on its own (libxml2 only): the build's binding checker
# (packaging/mdcheck.cpp) links it, so it must not pull in zip, dlopen or CLI code.
add_library(rotorsim_modeldesc STATIC
  model_description.cpp
  xml_document.cpp
  lexical.cpp)
target_include_directories(rotorsim_modeldesc PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rotorsim_modeldesc PUBLIC LibXml2::LibXml2)
