// The --input table (master/input_table.hpp): reading, its errors (file, line and column), and
// sampling it held or interpolated.
#include <gtest/gtest.h>

#include "master/input_table.hpp"
#include "master/model_description.hpp"

using namespace rotorsim::master;

namespace {

std::string input_table_error(const std::string& text) {
    try {
        parse_input_table(text, "in.csv");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(InputTable, ReadsHeaderRowsAndQuotedNames) {
    InputTable t = parse_input_table("\"time\",u,\"A.b, c\"\r\n0,1,true\n0.5, 2 ,false\n0.5,3,1\n\n", "in.csv");
    EXPECT_EQ(t.names, (std::vector<std::string>{"u", "A.b, c"}));
    EXPECT_EQ(t.times, (std::vector<double>{0, 0.5, 0.5}));
    EXPECT_EQ(t.lines, (std::vector<int>{2, 3, 4}));
    EXPECT_EQ(t.cells[1], (std::vector<std::string>{"2", "false"}));
}

TEST(InputTable, ErrorsNameFileLineAndColumn) {
    const std::pair<const char*, const char*> cases[] = {
        {"t,u\n0,1\n", "in.csv: line 1, column 1: the first column must be \"time\""},
        {"time\n0\n", "in.csv: line 1: no columns after \"time\""},
        {"time,u,u\n0,1,2\n", "in.csv: line 1, column 3: column \"u\" appears twice"},
        {"time,u,\n0,1,2\n", "in.csv: line 1, column 3: empty column name"},
        {"time,u\n0,1\n0.1,2,3\n", "in.csv: line 3: 3 fields, the header has 2"},
        {"time,u\n0,1\nx,2\n", "in.csv: line 3, column 1: \"x\" is not a finite time"},
        {"time,u\n0,1\n1,2\n0.5,3\n", "in.csv: line 4, column 1: time 0.5 is before the previous row's 1"},
        {"time,\"u\n0,1\n", "in.csv: line 1, column 2: unterminated quoted field"},
        {"time,u\n", "in.csv: no rows after the header"},
        {"", "in.csv: line 1: no header"},
    };
    for (const auto& [text, expected] : cases) {
        std::string msg = input_table_error(text);
        EXPECT_EQ(msg.rfind(expected, 0), 0u) << text << "\n  gave: " << msg;
    }
}

TEST(InputTable, HoldTakesTheLastRowAtOrBeforeTAndTheLaterOfRepeatedTimes) {
    const std::vector<double> times{1, 2, 2, 3}, values{10, 20, 25, 30};
    EXPECT_EQ(table_value(times, values, 0, 0, false), 10);  // before the table: first row
    EXPECT_EQ(table_value(times, values, 1.5, 0, false), 10);
    EXPECT_EQ(table_value(times, values, 2, 0, false), 25);  // the jump: later row from t = 2 on
    EXPECT_EQ(table_value(times, values, 2.9, 0, false), 25);
    EXPECT_EQ(table_value(times, values, 3, 0, false), 30);
    EXPECT_EQ(table_value(times, values, 99, 0, false), 30);  // after the table: last row
    // A row time reached up to the tolerance (a grid point rounded below it).
    EXPECT_EQ(table_value(times, values, 3 - 1e-12, 1e-10, false), 30);
    EXPECT_EQ(row_at(times, 2.5, 0), 2u);
}

TEST(InputTable, LinearInterpolatesBetweenRowsAndJumpsAtRepeatedTimes) {
    const std::vector<double> times{1, 2, 2, 4}, values{10, 20, 0, 8};
    EXPECT_EQ(table_value(times, values, 0.5, 0, true), 10);
    EXPECT_EQ(table_value(times, values, 1, 0, true), 10);
    EXPECT_EQ(table_value(times, values, 1.25, 0, true), 12.5);
    EXPECT_EQ(table_value(times, values, 2 - 1e-9, 0, true), 10 + (2 - 1e-9 - 1) * 10);  // the left limit, 20
    EXPECT_EQ(table_value(times, values, 2, 0, true), 0);
    EXPECT_EQ(table_value(times, values, 3, 0, true), 4);
    EXPECT_EQ(table_value(times, values, 4, 0, true), 8);
    EXPECT_EQ(table_value(times, values, 5, 0, true), 8);
    EXPECT_EQ(table_value(times, values, 4 - 1e-12, 1e-10, true), 8);  // a row time up to the tolerance: exact
}
