#include "cli/plots.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "analysis/published_trim_data.hpp"

namespace rotorsim::cli {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kKt = 1852.0 / 3600.0;

struct Axis {
    std::string label;
    double (*get)(const analysis::FlightCondition&);
    bool is_speed;
};

Axis sweep_axis(const std::vector<PointAnalysis>& r) {
    auto varies = [&](auto f) {
        for (const auto& p : r)
            if (f(p.trim.condition) != f(r.front().trim.condition)) return true;
        return false;
    };
    auto gamma = [](const analysis::FlightCondition& c) { return c.gamma * kDegPerRad; };
    auto chi = [](const analysis::FlightCondition& c) { return c.chi * kDegPerRad; };
    auto alt = [](const analysis::FlightCondition& c) { return c.altitude; };
    auto psi1 = [](const analysis::FlightCondition& c) { return c.psi1 * kDegPerRad; };
    if (varies(gamma)) return {"flight-path angle gamma [deg]", gamma, false};
    if (varies(chi)) return {"track angle chi [deg]", chi, false};
    if (varies(alt)) return {"altitude [m]", alt, false};
    if (varies(psi1)) return {"first-blade azimuth psi1 [deg]", psi1, false};
    return {"airspeed V [m/s]", [](const analysis::FlightCondition& c) { return c.speed; }, true};
}

template <class Table>
void write_points(const std::filesystem::path& file, const Table& t) {
    std::ofstream f(file);
    for (const auto& [kt, v] : t) f << kt * kKt << " " << v << "\n";
}

}  // namespace

bool gnuplot_available() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

std::string write_plots(const std::string& dir_name, const std::string& command, const std::vector<PointAnalysis>& r,
                        const OutputSettings& s) {
    namespace fs = std::filesystem;
    if (r.empty()) return "no points: no plots";
    const fs::path dir(dir_name);
    fs::create_directories(dir);
    const Axis ax = sweep_axis(r);
    const bool overlay = ax.is_speed && s.vehicle == "bo105";
    std::ofstream gp(dir / (command + ".gp"));
    gp << "set terminal svg size 1000,750 dynamic enhanced font 'Helvetica,12'\nset grid\nset key box opaque\n";
    gp << "set xlabel '" << ax.label << "'\n";
    std::vector<std::string> outputs;
    if (command == "trim") {
        std::ofstream d(dir / "trim.dat");
        // Columns: the first four pilot controls and the first rotor's flapping (the thesis's
        // trim plots); total rotor power.
        d << "# x control1..4 pitch roll beta0 beta1s beta1c power_kW (angles deg)\n";
        auto control = [](const analysis::TrimResult& t, std::size_t i) { return i < t.controls.size() ? t.controls[i] * kDegPerRad : NAN; };
        auto first_output = [](const analysis::TrimResult& t, const std::string& suffix) {
            for (std::size_t i = 0; i < t.output_names.size(); ++i)
                if (t.output_names[i].ends_with(suffix)) return t.outputs[i];
            return static_cast<double>(NAN);
        };
        for (const auto& p : r) {
            const auto& t = p.trim;
            if (!t.converged) continue;  // failed points are not plotted (they are in the table)
            double power = 0.0;
            for (std::size_t i = 0; i < t.output_names.size(); ++i)
                if (t.output_names[i].ends_with(".power")) power += t.outputs[i];
            d << fmt::format("{:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\n",
                             ax.get(t.condition), control(t, 0), control(t, 1), control(t, 2), control(t, 3),
                             t.pitch * kDegPerRad, t.roll * kDegPerRad, first_output(t, ".beta0") * kDegPerRad,
                             first_output(t, ".beta1s") * kDegPerRad, first_output(t, ".beta1c") * kDegPerRad, power / 1e3);
        }
        if (overlay) {
            namespace pub = analysis::published;
            write_points(dir / "ft_theta0.dat", pub::bo105_collective);
            write_points(dir / "ft_theta1s.dat", pub::bo105_longitudinal_cyclic);
            write_points(dir / "ft_theta1c.dat", pub::bo105_lateral_cyclic);
            write_points(dir / "ft_thetaT.dat", pub::bo105_tail_collective);
            write_points(dir / "ft_pitch.dat", pub::bo105_pitch);
            write_points(dir / "ft_power.dat", pub::bo105_power_kw);
        }
        const std::string model = s.vehicle + " model (trim)";
        auto ft = [&](const std::string& f) {
            return overlay ? ", 'ft_" + f + ".dat' u 1:2 w p pt 7 ps 0.8 t 'flight test (Padfield 1996, digitised)'"
                           : std::string();
        };
        gp << "set output 'trim_controls.svg'\nset multiplot layout 2,2 title '" << s.vehicle << ": trimmed controls'\n";
        const char* names[4][3] = {{"2", "collective theta0 [deg]", "theta0"},
                                   {"3", "longitudinal cyclic theta1s [deg] (R frame)", "theta1s"},
                                   {"4", "lateral cyclic theta1c [deg] (R frame)", "theta1c"},
                                   {"5", "tail collective thetaT [deg]", "thetaT"}};
        for (auto& n : names)
            gp << "set ylabel '" << n[1] << "'\nplot 'trim.dat' u 1:" << n[0] << " w lp pt 6 t '" << model << "'"
               << ft(n[2]) << "\n";
        gp << "unset multiplot\n";
        gp << "set output 'trim_attitudes.svg'\nset multiplot layout 1,2 title '" << s.vehicle << ": trimmed attitude'\n"
           << "set ylabel 'pitch [deg]'\nplot 'trim.dat' u 1:6 w lp pt 6 t '" << model << "'" << ft("pitch") << "\n"
           << "set ylabel 'roll [deg]'\nplot 'trim.dat' u 1:7 w lp pt 6 t '" << model << "'\nunset multiplot\n";
        gp << "set output 'trim_flapping.svg'\nset ylabel 'flapping [deg] (R frame)'\nset title '" << s.vehicle
           << ": trimmed flapping'\nplot 'trim.dat' u 1:8 w lp t 'beta0', '' u 1:9 w lp t 'beta1s', '' u 1:10 w lp t "
              "'beta1c'\nunset title\n";
        gp << "set output 'trim_power.svg'\nset ylabel 'main-rotor power [kW]'\nplot 'trim.dat' u 1:11 w lp pt 6 t '"
           << model << "'" << ft("power") << "\n";
        outputs = {"trim_controls.svg", "trim_attitudes.svg", "trim_flapping.svg", "trim_power.svg"};
    } else if (command == "linearise") {
        const std::vector<std::string> sel{"X_u", "Z_w", "M_q", "M_u", "M_w", "L_p", "L_v", "N_r", "N_v"};
        std::ofstream d(dir / "derivatives.dat");
        d << "# x";
        for (const auto& n : sel) d << " " << n;
        d << "\n";
        for (const auto& p : r) {
            if (!p.has_lin) continue;
            d << fmt::format("{:.6g}", ax.get(p.trim.condition));
            for (const auto& n : sel) d << fmt::format(" {:.8g}", p.lin.derivatives(n));
            d << "\n";
        }
        gp << "set output 'derivatives.svg'\nset multiplot layout 3,3 title '" << s.vehicle
           << ": Padfield-normalised derivatives (steady rotor)'\nunset key\n";
        for (std::size_t i = 0; i < sel.size(); ++i)
            gp << "set ylabel '" << sel[i] << "'\nplot 'derivatives.dat' u 1:" << i + 2 << " w lp pt 6\n";
        gp << "unset multiplot\n";
        outputs = {"derivatives.svg"};
    } else {
        std::ofstream d(dir / "loci.dat");
        d << "# x real imag   (each complex pair twice)\n";
        for (const auto& p : r) {
            if (!p.has_lin) continue;
            for (const auto& m : selected_modes(p, s)) {
                d << fmt::format("{:.6g} {:.8g} {:.8g}\n", ax.get(p.trim.condition), m.eigenvalue.real(), m.eigenvalue.imag());
                if (m.oscillatory)
                    d << fmt::format("{:.6g} {:.8g} {:.8g}\n", ax.get(p.trim.condition), m.eigenvalue.real(),
                                     -m.eigenvalue.imag());
            }
        }
        gp << "set output 'modes_loci.svg'\nset xlabel 'real part [1/s]'\nset ylabel 'imaginary part [rad/s]'\n"
           << "set title '" << s.vehicle << ": eigenvalue loci (" << (s.unsteady ? "unsteady" : "steady")
           << " rotor), colour: " << ax.label << "'\nset cblabel '" << ax.label << "'\nset palette rgb 33,13,10\n"
           << "set xzeroaxis lt -1\nset yzeroaxis lt -1\n"
           << "plot 'loci.dat' u 2:3:1 w p pt 7 ps 0.7 palette notitle\n";
        outputs = {"modes_loci.svg"};
    }
    gp.close();
    if (!gnuplot_available())
        return fmt::format("gnuplot not found: wrote the data and {} but no SVG", (dir / (command + ".gp")).string());
    const std::string cmd = fmt::format("cd '{}' && gnuplot '{}.gp' 2> gnuplot.log", dir.string(), command);
    if (std::system(cmd.c_str()) != 0) return fmt::format("gnuplot failed, see {}", (dir / "gnuplot.log").string());
    std::string msg = "wrote";
    for (const auto& o : outputs) {
        msg += ' ';
        msg += (dir / o).string();
    }
    return msg;
}

}  // namespace rotorsim::cli
