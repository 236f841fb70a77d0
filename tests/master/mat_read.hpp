#pragma once
// Reading back the MAT-files the master writes, with libmatio (the tests that check them link it).
#include <string>
#include <vector>

namespace master_test {

struct MatContents {
    int version = 0;                  // 5 or 73
    std::vector<std::string> names;   // variables in file order
};
// Throws std::runtime_error if the file does not open as a MAT-file.
MatContents mat_contents(const std::string& path);
// An N x 1 double variable; throws if it is missing or not one.
std::vector<double> mat_doubles(const std::string& path, const std::string& name);
// An N x 1 cell array of char rows; throws if it is missing or not one.
std::vector<std::string> mat_strings(const std::string& path, const std::string& name);

}  // namespace master_test
