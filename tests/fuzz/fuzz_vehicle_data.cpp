// libFuzzer target: the vehicle data file reader. vehicle::DataTable (TOML via toml++) parses
// the text, read_configuration maps it to a HelicopterConfiguration, and HelicopterModel's
// constructor validates it (every component checks its parameters) as when a model is built
// from a data file. Missing keys, wrong types and out-of-range values must all end as
// model::ModelError naming the file and key; anything else (crash, other exception, UB) is a finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "model/model.hpp"
#include "vehicle/data_table.hpp"
#include "vehicle/helicopter_model.hpp"

using namespace rotorsim;

namespace {
bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// What read_configuration promises: every number it returns is finite (DataTable refuses
// nan/inf), whatever range checks the model then applies.
void check(const vehicle::HelicopterConfiguration& c) {
    const auto& mr = c.main_rotor;
    if (!finite(c.cg) || !finite(mr.hub_position) || !finite(c.tail_rotor.position) || !finite(c.stabiliser.position) ||
        !finite(c.fin.position) || (c.fuselage.reference_point && !finite(*c.fuselage.reference_point)))
        std::abort();
    if (!std::isfinite(mr.radius) || !std::isfinite(mr.precone) || !std::isfinite(c.mass.mass)) std::abort();
    for (const auto& p : c.landing_gear.points)
        if (!finite(p.position) || !std::isfinite(p.stiffness) || !std::isfinite(p.damping)) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        vehicle::DataTable table(text, "fuzz.toml");
        vehicle::HelicopterConfiguration c = vehicle::read_configuration(table);
        check(c);
        vehicle::HelicopterModel model(c);
        if (model.state_size() < vehicle::HelicopterModel::kRotorOffset + 2) std::abort();
    } catch (const model::ModelError&) {
    }
    return 0;
}
