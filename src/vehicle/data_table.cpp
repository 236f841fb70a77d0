#include "vehicle/data_table.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>

#include <toml++/toml.h>

#include "model/model.hpp"
#include "vehicle/toml_shield.hpp"

namespace rotorsim::vehicle {

namespace {

// Maps the stand-ins of string values back (toml_shield.hpp); refuses keys that hold one.
void unshield(toml::node& n, const std::string& source) {
    if (auto* t = n.as_table()) {
        for (auto&& [k, v] : *t) {
            if (has_toml_stand_in(k.str()))
                throw model::ModelError(source + ":" + std::to_string(k.source().begin.line) + ": key \"" +
                                        unshield_toml_text(k.str()) + "\": characters like these are not supported in keys");
            unshield(v, source);
        }
    } else if (auto* a = n.as_array()) {
        for (auto& e : *a) unshield(e, source);
    } else if (auto* str = n.as_string()) {
        str->get() = unshield_toml_text(str->get());
    }
}

}  // namespace

DataTable::DataTable(std::string_view text, std::string source) : source_(std::move(source)) {
    const std::string shielded = shield_toml_text(text, source_);  // toml_shield.hpp: a toml++ 3.3.0 bug
    try {
        root_ = new toml::table(toml::parse(shielded.empty() ? text : std::string_view(shielded), source_));
    } catch (const toml::parse_error& e) {
        const auto& where = e.source().begin;
        throw model::ModelError(source_ + ":" + std::to_string(where.line) + ": " + unshield_toml_text(e.description()));
    }
    if (!shielded.empty()) {
        try {
            unshield(*root_, source_);
        } catch (...) {
            delete root_;
            throw;
        }
    }
}

DataTable::~DataTable() { delete root_; }

void DataTable::fail(const std::string& key, const std::string& what) const {
    throw model::ModelError(source_ + ": " + key + ": " + what);
}

bool DataTable::has(const std::string& key) const { return static_cast<bool>(root_->at_path(key)); }

double DataTable::number(const std::string& key) const {
    const auto node = root_->at_path(key);
    if (!node) fail(key, "missing");
    if (auto v = node.value<double>()) {
        if (!std::isfinite(*v)) fail(key, "not finite");
        return *v;
    }
    fail(key, "not a number");
}

double DataTable::angle(const std::string& key_deg) const { return number(key_deg) * std::numbers::pi / 180.0; }

int DataTable::integer(const std::string& key) const {
    const auto node = root_->at_path(key);
    if (!node) fail(key, "missing");
    if (auto v = node.value_exact<int64_t>()) {
        // TOML integers are 64-bit: a value outside int must be an error, not silently wrapped
        // (blades = 4294967299 would otherwise read as 3 and pass every range check).
        if (*v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max())
            fail(key, "out of range (" + std::to_string(*v) + ")");
        return static_cast<int>(*v);
    }
    fail(key, "not an integer");
}

std::string DataTable::text(const std::string& key) const {
    const auto node = root_->at_path(key);
    if (!node) fail(key, "missing");
    if (auto v = node.value<std::string>()) return *v;
    fail(key, "not a string");
}

std::vector<double> DataTable::numbers(const std::string& key) const {
    const auto node = root_->at_path(key);
    if (!node) fail(key, "missing");
    const toml::array* a = node.as_array();
    if (!a) fail(key, "not an array");
    std::vector<double> out;
    for (const auto& e : *a) {
        auto v = e.value<double>();
        if (!v || !std::isfinite(*v)) fail(key, "holds a non-number");
        out.push_back(*v);
    }
    return out;
}

Eigen::Vector3d DataTable::vector3(const std::string& key) const {
    const auto v = numbers(key);
    if (v.size() != 3) fail(key, "needs 3 numbers (x, y, z)");
    return {v[0], v[1], v[2]};
}

std::vector<Eigen::Vector3d> DataTable::vectors3(const std::string& key) const {
    const auto node = root_->at_path(key);
    if (!node) fail(key, "missing");
    const toml::array* a = node.as_array();
    if (!a) fail(key, "not an array");
    std::vector<Eigen::Vector3d> out;
    for (const auto& e : *a) {
        const toml::array* p = e.as_array();
        if (!p || p->size() != 3) fail(key, "needs [x, y, z] entries");
        Eigen::Vector3d v;
        for (int i = 0; i < 3; ++i) {
            auto x = (*p)[static_cast<std::size_t>(i)].value<double>();
            // nan/inf are refused as in numbers(), so the message names the key (fuzzing contract).
            if (!x || !std::isfinite(*x)) fail(key, "holds a non-number");
            v[i] = *x;
        }
        out.push_back(v);
    }
    return out;
}

}  // namespace rotorsim::vehicle
