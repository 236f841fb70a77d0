# librotorsim: physics and analysis, no FMI, no zip, no CLI parsing (DESIGN.md).
# Every .cpp below src/ (except the CLI) belongs to the library.
file(GLOB_RECURSE ROTORSIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ROTORSIM_SOURCES EXCLUDE REGEX "/cli/")
add_library(rotorsim STATIC ${ROTORSIM_SOURCES})
target_include_directories(rotorsim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotorsim PUBLIC Eigen3::Eigen rotorsim_sundials rotorsim_toml)
# Linked into FMUs: keep every symbol hidden so only fmi2* leave a .so.
set_target_properties(rotorsim PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
