// Reading a helicopter configuration from its data file (src/vehicle/data/<vehicle>.toml).
#include <cmath>

#include "model/model.hpp"
#include "vehicle/data_table.hpp"
#include "vehicle/helicopter_model.hpp"

namespace rotorsim::vehicle {

namespace {

rotor::InflowModel inflow_model_named(const std::string& name, const DataTable& d) {
    if (name == "pitt_peters_nonuniform") return rotor::InflowModel::pitt_peters_nonuniform;
    if (name == "pitt_peters_uniform") return rotor::InflowModel::pitt_peters_uniform;
    if (name == "quasi_dynamic_uniform") return rotor::InflowModel::quasi_dynamic_uniform;
    throw model::ModelError(d.source() + ": inflow.model: unknown model '" + name +
                            "' (pitt_peters_nonuniform, pitt_peters_uniform, quasi_dynamic_uniform)");
}

airframe::Cubic cubic(const DataTable& d, const std::string& key) {
    const auto c = d.numbers(key);
    if (c.size() != 4) throw model::ModelError(d.source() + ": " + key + ": needs 4 polynomial coefficients");
    return {c[0], c[1], c[2], c[3]};
}

}  // namespace

HelicopterConfiguration read_configuration(const DataTable& d) {
    HelicopterConfiguration c;
    c.name = d.text("name");
    c.mass = {d.number("mass.mass"), d.number("mass.ixx"), d.number("mass.iyy"), d.number("mass.izz"),
              d.number("mass.ixz")};
    c.cg = d.vector3("mass.cg");

    auto& mr = c.main_rotor;
    mr.rotation_sense = d.integer("main_rotor.rotation");
    mr.blade_count = d.integer("main_rotor.blades");
    mr.radius = d.number("main_rotor.radius");
    mr.rotor_speed = d.number("main_rotor.speed");
    mr.chord = d.number("main_rotor.chord");
    mr.twist = d.number("main_rotor.twist");
    mr.root_cutout = d.number("main_rotor.root_cutout");
    mr.segment_count = d.integer("main_rotor.segments");
    const std::string layout = d.text("main_rotor.segment_layout");
    if (layout == "equal_annuli") mr.distribution = rotor::SegmentDistribution::equal_annuli;
    else if (layout == "equal_length") mr.distribution = rotor::SegmentDistribution::equal_length;
    else throw model::ModelError(d.source() + ": main_rotor.segment_layout: '" + layout +
                                 "' is neither equal_annuli nor equal_length");
    mr.hinge_offset = d.number("main_rotor.hinge_offset");
    mr.flap_inertia = d.number("main_rotor.flap_inertia");
    mr.flap_spring = d.number("main_rotor.flap_spring");
    mr.precone = d.angle("main_rotor.precone_deg");
    mr.delta3 = d.angle("main_rotor.delta3_deg");
    mr.shaft_tilt = d.angle("main_rotor.shaft_tilt_deg");
    mr.hub_position = d.vector3("main_rotor.hub");
    auto& sec = mr.section;
    sec.lift_slope = d.number("main_rotor.lift_slope");
    sec.cd0 = d.number("main_rotor.section.cd0");
    sec.cd1 = d.number("main_rotor.section.cd1");
    sec.cd2 = d.number("main_rotor.section.cd2");
    sec.large_angle_lift = d.number("main_rotor.section.large_angle_lift");
    sec.large_angle_drag_d = d.number("main_rotor.section.large_angle_drag_d");
    sec.large_angle_drag_e = d.number("main_rotor.section.large_angle_drag_e");
    sec.blend_start = d.angle("main_rotor.section.blend_start_deg");
    sec.blend_width = d.angle("main_rotor.section.blend_width_deg");
    mr.inflow.model = inflow_model_named(d.text("inflow.model"), d);
    mr.inflow.time_constant = d.number("inflow.time_constant");

    auto& tr = c.tail_rotor;
    tr.radius = d.number("tail_rotor.radius");
    tr.rotor_speed = d.number("tail_rotor.speed");
    tr.blade_count = d.integer("tail_rotor.blades");
    tr.chord = d.number("tail_rotor.chord");
    tr.lift_slope = d.number("tail_rotor.lift_slope");
    tr.twist = d.number("tail_rotor.twist");
    tr.position = d.vector3("tail_rotor.hub");
    tr.thrust_direction = Vec3(0.0, mr.rotation_sense, 0.0);  // spec CHOICE 15: n_T = (0, s, 0)
    tr.blockage_factor = airframe::fin_blockage_factor(d.number("tail_rotor.fin_blockage_area"), tr.radius);
    tr.time_constant = d.number("tail_rotor.time_constant");

    auto surface = [&](const std::string& k, airframe::SurfacePlane plane) {
        airframe::LiftingSurfaceParameters s;
        s.plane = plane;
        s.area = d.number(k + ".area");
        s.position = d.vector3(k + ".position");
        s.incidence = d.angle(k + ".incidence_deg");
        s.lift_slope = d.number(k + ".lift_slope");
        if (d.has(k + ".lift_cubic")) s.lift_cubic = d.number(k + ".lift_cubic");
        s.aspect_ratio = d.number(k + ".aspect_ratio");
        return s;
    };
    c.stabiliser = surface("stabiliser", airframe::SurfacePlane::horizontal);
    c.fin = surface("fin", airframe::SurfacePlane::vertical);

    auto& f = c.fuselage;
    f.model = airframe::FuselageModel::padfield;
    f.fits = {cubic(d, "fuselage.x"), cubic(d, "fuselage.z"), cubic(d, "fuselage.m"), cubic(d, "fuselage.y"),
              cubic(d, "fuselage.n")};
    f.tables = airframe::padfield_table_4b4();
    f.plan_area = d.number("fuselage.plan_area");
    f.side_area = d.number("fuselage.side_area");
    f.length = d.number("fuselage.length");
    const double v_ref = d.number("fuselage.reference_speed");
    f.reference_dynamic_pressure = 0.5 * 1.225 * v_ref * v_ref;  // Padfield's fits: sea level, 100 ft/s
    f.reference_point = d.vector3("fuselage.position");

    for (const Vec3& at : d.vectors3("landing_gear.points"))
        c.landing_gear.points.push_back(
            {at, d.number("landing_gear.stiffness"), d.number("landing_gear.damping"), d.number("landing_gear.friction")});
    return c;
}

HelicopterConfiguration builtin_configuration(const std::string& vehicle) {
    const std::string_view text = builtin_vehicle_data(vehicle);
    if (text.empty()) throw model::ModelError("no built-in vehicle named '" + vehicle + "' (puma, bo105)");
    return read_configuration(DataTable(text, vehicle + ".toml"));
}

}  // namespace rotorsim::vehicle
