# Writes OUTPUT, a C++ file defining rotorsim::vehicle::builtin_vehicle_data(name) over the TOML
# files INPUTS (name = file name without .toml). Run by the build (src/CMakeLists.txt).
set(body "")
foreach(f ${INPUTS})
  get_filename_component(name ${f} NAME_WE)
  file(READ ${f} text)
  string(APPEND body "    if (name == \"${name}\") return R\"rotorsim_toml(${text})rotorsim_toml\";\n")
endforeach()
file(WRITE ${OUTPUT} "// Generated from src/vehicle/data/*.toml by src/vehicle/embed_vehicle_data.cmake. Do not edit.
#include <string_view>

namespace rotorsim::vehicle {

std::string_view builtin_vehicle_data(std::string_view name) {
${body}    return {};
}

}  // namespace rotorsim::vehicle
")
