// The result writers on their own: MAT variable names, --output-interval's choice of rows, and
// MAT-files read back with libmatio.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "../mat_read.hpp"
#include "../test_support.hpp"
#include "master/mat_writer.hpp"
#include "master/model_description.hpp"
#include "master/output_interval.hpp"

using namespace rotorsim::master;
using namespace master_test;

namespace {

// Records what it is handed, row by row, as text.
struct Recorder final : ResultWriter {
    std::vector<std::string>* rows;
    bool* closed;
    Recorder(std::vector<std::string>* r, bool* c) : rows(r), closed(c) {}
    void header(const std::vector<std::string>&) override {}
    void begin_row(double t) override { rows->push_back(std::to_string(t)); }
    void real(double v) override { rows->back() += " r" + std::to_string(v); }
    void integer(long v) override { rows->back() += " i" + std::to_string(v); }
    void text(const std::string& v) override { rows->back() += " s" + v; }
    void end_row() override { rows->back() += ";"; }
    void close() override { *closed = true; }
};

void feed(ResultWriter& w, double t) {
    w.begin_row(t);
    w.real(t);
    w.integer(7);
    w.text("a");
    w.end_row();
}

TEST(Results, MatVariableNamesAreMatlabIdentifiers) {
    EXPECT_EQ(mat_variable_name("x"), "x");
    EXPECT_EQ(mat_variable_name("heli.rotor[1].omega"), "heli_rotor_1__omega");
    EXPECT_EQ(mat_variable_name("der(x)"), "der_x_");
    EXPECT_EQ(mat_variable_name("_x"), "v__x");
    EXPECT_EQ(mat_variable_name("1st"), "v_1st");
    EXPECT_EQ(mat_variable_name("end"), "end_");
    EXPECT_EQ(mat_variable_name("Rotor.end"), "Rotor_end");
    EXPECT_EQ(mat_variable_name("gr\xC3\xBC\xC3\x9F"), "gr____");
}

TEST(Results, StepsPerOutputIsAWholeNumberOfSteps) {
    EXPECT_EQ(steps_per_output(0.3, 0.1), 3u);  // 0.3 / 0.1 = 2.9999999999999996
    EXPECT_EQ(steps_per_output(0.1, 0.1), 1u);
    EXPECT_EQ(steps_per_output(1, 1e-3), 1000u);
    EXPECT_EQ(steps_per_output(0.25, 0.1), 0u);
    EXPECT_EQ(steps_per_output(0.05, 0.1), 0u);  // shorter than a step
    EXPECT_EQ(steps_per_output(0, 0.1), 0u);
    EXPECT_EQ(steps_per_output(-0.2, 0.1), 0u);
}

TEST(Results, DecimationKeepsTheGridRowsAndTheLastRow) {
    std::vector<std::string> rows;
    bool closed = false;
    {
        DecimatingWriter w(std::make_unique<Recorder>(&rows, &closed), 0.3, 0.1);
        for (int i = 0; i <= 10; ++i) feed(w, 0.5 + 0.1 * i);  // on the grid t0 + i h with t0 = 0.5
        EXPECT_EQ(rows.size(), 4u);  // 0.5, 0.8, 1.1, 1.4 so far; 1.5 is held
        w.close();
        EXPECT_TRUE(closed);
    }
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_EQ(rows[0], "0.500000 r0.500000 i7 sa;");
    EXPECT_EQ(rows[1].substr(0, 8), "0.800000");
    EXPECT_EQ(rows[3].substr(0, 8), "1.400000");
    EXPECT_EQ(rows[4], "1.500000 r1.500000 i7 sa;");  // the last row, passed on by close()
}

TEST(Results, DecimationPassesOnTheLastCompletedRowWhenDestroyedOnAFailurePath) {
    std::vector<std::string> rows;
    bool closed = false;
    {
        DecimatingWriter w(std::make_unique<Recorder>(&rows, &closed), 0.2, 0.1);
        for (int i = 0; i <= 3; ++i) feed(w, 0.1 * i);
        w.begin_row(0.4);  // a row never finished: not passed on
        w.real(1);
    }
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[2].substr(0, 8), "0.300000");
    EXPECT_TRUE(closed);
}

TEST(Results, DecimationOnAnIntervalThatIsNotAMultipleOfTheRunLength) {
    std::vector<std::string> rows;
    bool closed = false;
    DecimatingWriter w(std::make_unique<Recorder>(&rows, &closed), 0.4, 0.1);
    for (int i = 0; i <= 8; ++i) feed(w, 0.1 * i);  // 0.8 is itself on the output grid
    w.close();
    ASSERT_EQ(rows.size(), 3u);  // 0, 0.4, 0.8: the last row is not written twice
    EXPECT_EQ(rows[2].substr(0, 8), "0.800000");
}

struct MatFile : ::testing::Test {
    Sandbox sb;
    std::string path = sb.cwd + "/r.mat";
};

TEST_F(MatFile, RoundTripsDoublesIntegersAndStringsIncludingEmptyOnes) {
    MatWriter w(path, MatVersion::V5);
    w.header({"A.x", "A.n", "A.s"});
    const double xs[] = {0.1, 1e-300, -2.5e17};
    const char* ss[] = {"hello", "", "gr\xC3\xBC\xC3\x9F \xE2\x82\xAC \xF0\x9F\x9A\x81"};  // UTF-8 "grüß € 🚁"
    for (int i = 0; i < 3; ++i) {
        w.begin_row(0.30000000000000004 * i);
        w.real(xs[i]);
        w.integer(-3 + i);
        w.text(ss[i]);
        w.end_row();
    }
    w.close();
    auto c = mat_contents(path);
    EXPECT_EQ(c.version, 5);
    EXPECT_EQ(c.names, (std::vector<std::string>{"time", "A_x", "A_n", "A_s"}));
    EXPECT_EQ(mat_doubles(path, "time"), (std::vector<double>{0, 0.30000000000000004, 0.6000000000000001}));
    EXPECT_EQ(mat_doubles(path, "A_x"), (std::vector<double>{0.1, 1e-300, -2.5e17}));
    EXPECT_EQ(mat_doubles(path, "A_n"), (std::vector<double>{-3, -2, -1}));
    EXPECT_EQ(mat_strings(path, "A_s"), (std::vector<std::string>{"hello", "", ss[2]}));
}

TEST_F(MatFile, TextThatIsNotUtf8BecomesReplacementCharacters) {
    MatWriter w(path, MatVersion::V5);
    w.header({"s"});
    w.begin_row(0);
    w.text("a\xFF" "b\xC3");  // a stray byte, then a sequence cut short
    w.end_row();
    w.close();
    EXPECT_EQ(mat_strings(path, "s"), std::vector<std::string>{"a\xEF\xBF\xBD" "b\xEF\xBF\xBD"});
}

TEST_F(MatFile, NoRowsGiveEmptyVariables) {
    MatWriter w(path, MatVersion::V5);
    w.header({"y"});
    w.close();
    EXPECT_EQ(mat_contents(path).names, (std::vector<std::string>{"time", "y"}));
    EXPECT_TRUE(mat_doubles(path, "time").empty());
    EXPECT_TRUE(mat_doubles(path, "y").empty());
}

TEST_F(MatFile, AnUnfinishedRowIsDropped) {
    {
        MatWriter w(path, MatVersion::V5);
        w.header({"y", "z"});
        w.begin_row(0);
        w.real(1);
        w.real(2);
        w.end_row();
        w.begin_row(1);
        w.real(3);  // the destructor closes: only the completed row is written
    }
    EXPECT_EQ(mat_doubles(path, "time"), std::vector<double>{0});
    EXPECT_EQ(mat_doubles(path, "z"), std::vector<double>{2});
}

TEST_F(MatFile, NamesThatCollideAreRefusedBeforeTheFileExists) {
    for (const auto& cols : {std::vector<std::string>{"a.b", "a_b"}, std::vector<std::string>{"x", "time"}}) {
        MatWriter w(path, MatVersion::V5);
        try {
            w.header(cols);
            FAIL() << "accepted " << cols[0] << ", " << cols[1];
        } catch (const InputError& e) {
            const std::string why = cols[1] == "time" ? "reserved for the time" : "taken by column \"a.b\"";
            EXPECT_EQ(std::string(e.what()), path + ": column \"" + cols[1] + "\": MAT variable \"" +
                                                 mat_variable_name(cols[1]) + "\" is " + why +
                                                 " (leave one out with --record-only, or write .csv)");
        }
        EXPECT_FALSE(std::filesystem::exists(path));
    }
}

TEST_F(MatFile, Version73IsHdf5WhenThisLibmatioHasIt) {
    MatWriter w(path, MatVersion::V73);
    w.header({"y", "s"});
    w.begin_row(0.5);
    w.real(2);
    w.text("gr\xC3\xBC\xC3\x9F");
    w.end_row();
    w.close();
    if (w.version() == MatVersion::V5) GTEST_SKIP() << "libmatio without HDF5: written as v5 (a note says so)";
    EXPECT_EQ(mat_contents(path).version, 73);
    EXPECT_EQ(read_text(path).substr(512, 4), "\x89HDF");  // HDF5 superblock after MATLAB's 512-byte header
    EXPECT_EQ(mat_doubles(path, "time"), std::vector<double>{0.5});
    EXPECT_EQ(mat_doubles(path, "y"), std::vector<double>{2});
    EXPECT_EQ(mat_strings(path, "s"), std::vector<std::string>{"gr\xC3\xBC\xC3\x9F"});
}

}  // namespace
