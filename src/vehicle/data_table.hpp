#pragma once
// Typed, checked access to one vehicle data file (TOML). Every failure names the file and the
// key ("puma.toml: main_rotor.radius: missing"), so a bad data file is found at once.
// Keys ending in _deg hold degrees and are read back in radians by angle().
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

namespace toml {
inline namespace v3 {
class table;
}
}  // namespace toml

namespace rotorsim::vehicle {

class DataTable {
public:
    // Parse TOML text; `source` names it in messages (a file name).
    DataTable(std::string_view text, std::string source);
    ~DataTable();
    DataTable(const DataTable&) = delete;
    DataTable& operator=(const DataTable&) = delete;

    double number(const std::string& key) const;            // "section.key"
    double angle(const std::string& key_deg) const;          // reads key_deg (degrees), returns rad
    int integer(const std::string& key) const;
    std::string text(const std::string& key) const;
    Eigen::Vector3d vector3(const std::string& key) const;
    std::vector<double> numbers(const std::string& key) const;
    std::vector<Eigen::Vector3d> vectors3(const std::string& key) const;
    bool has(const std::string& key) const;
    const std::string& source() const { return source_; }

private:
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;
    std::string source_;
    toml::table* root_;
};

// The text of a data file compiled into the library (src/vehicle/data/<name>.toml), or empty.
std::string_view builtin_vehicle_data(std::string_view name);

}  // namespace rotorsim::vehicle
