#include "mat_read.hpp"

#include <memory>
#include <stdexcept>

#include <matio.h>

namespace master_test {
namespace {

struct MatCloser {
    void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
    void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Mat = std::unique_ptr<mat_t, MatCloser>;
using Var = std::unique_ptr<matvar_t, VarFreer>;

Mat open(const std::string& path) {
    Mat m(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
    if (!m) throw std::runtime_error(path + ": not a MAT-file libmatio opens");
    return m;
}

Var read(mat_t* m, const std::string& path, const std::string& name) {
    Var v(Mat_VarRead(m, name.c_str()));
    if (!v) throw std::runtime_error(path + ": no variable " + name);
    return v;
}

void expect_column(const matvar_t* v, const std::string& name) {
    if (v->rank != 2 || v->dims[1] != 1) throw std::runtime_error(name + ": not an N x 1 variable");
}

std::string utf8_of_utf16(const unsigned short* u, std::size_t n) {
    std::string out;
    for (std::size_t i = 0; i < n; ++i) {
        unsigned long c = u[i];
        if (c >= 0xD800 && c < 0xDC00 && i + 1 < n) c = 0x10000 + ((c - 0xD800) << 10) + (u[++i] - 0xDC00);
        if (c < 0x80) {
            out += static_cast<char>(c);
        } else if (c < 0x800) {
            out += static_cast<char>(0xC0 | (c >> 6));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
            out += static_cast<char>(0xE0 | (c >> 12));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (c >> 18));
            out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        }
    }
    return out;
}

}  // namespace

MatContents mat_contents(const std::string& path) {
    Mat m = open(path);
    MatContents c;
    c.version = Mat_GetVersion(m.get()) == MAT_FT_MAT73 ? 73 : 5;
    while (matvar_t* v = Mat_VarReadNextInfo(m.get())) {
        c.names.push_back(v->name ? v->name : "");
        Mat_VarFree(v);
    }
    return c;
}

std::vector<double> mat_doubles(const std::string& path, const std::string& name) {
    Mat m = open(path);
    Var v = read(m.get(), path, name);
    if (v->class_type != MAT_C_DOUBLE || v->data_type != MAT_T_DOUBLE || v->isComplex)
        throw std::runtime_error(name + ": not a real double matrix");
    expect_column(v.get(), name);
    const auto* d = static_cast<const double*>(v->data);
    return std::vector<double>(d, d + v->dims[0]);
}

std::vector<std::string> mat_strings(const std::string& path, const std::string& name) {
    Mat m = open(path);
    Var v = read(m.get(), path, name);
    if (v->class_type != MAT_C_CELL) throw std::runtime_error(name + ": not a cell array");
    expect_column(v.get(), name);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v->dims[0]; ++i) {
        matvar_t* s = Mat_VarGetCell(v.get(), static_cast<int>(i));
        if (!s || s->class_type != MAT_C_CHAR) throw std::runtime_error(name + ": a cell that is not char");
        const std::size_t n = s->dims[0] * s->dims[1];
        if (s->data_size == 1) {  // UTF-8 (v5 as written)
            const auto* c = static_cast<const char*>(s->data);
            out.emplace_back(c ? c : "", c ? n : 0);
        } else if (s->data_size == 2) {  // UTF-16 code units (MATLAB's own char; v7.3)
            out.push_back(utf8_of_utf16(static_cast<const unsigned short*>(s->data), n));
        } else {
            throw std::runtime_error(name + ": char data of " + std::to_string(s->data_size) + " bytes");
        }
    }
    return out;
}

}  // namespace master_test
