#include <gtest/gtest.h>

#include "master/csv_compare.hpp"
#include "master/csv_writer.hpp"
#include "master/model_description.hpp"

using namespace rotorsim::master;

TEST(Csv, QuotingRoundTrips) {
    EXPECT_EQ(csv_quote("a"), "a");
    EXPECT_EQ(csv_quote("a,b"), "\"a,b\"");
    EXPECT_EQ(csv_quote("say \"hi\""), "\"say \"\"hi\"\"\"");
    CsvTable t = parse_csv("time,\"a,b\"\n0,\"x\"\"y\"\n1,\"multi\nline\"\n", "t.csv");
    ASSERT_EQ(t.columns.size(), 2u);
    EXPECT_EQ(t.columns[1], "a,b");
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0][1], "x\"y");
    EXPECT_EQ(t.rows[1][1], "multi\nline");
}

TEST(Csv, CompareToleranceIsAtolPlusRtolTimesReference) {
    CsvTable ref = parse_csv("time,v\n0,100\n", "r");
    CsvTable in = parse_csv("time,v\n0,100.5\n", "a");
    CsvTable out = parse_csv("time,v\n0,100.7\n", "b");
    EXPECT_TRUE(compare_csv(in, ref, 1e-3, 0.45).ok);   // 0.5 <= 0.45 + 0.1
    EXPECT_FALSE(compare_csv(out, ref, 1e-3, 0.45).ok);  // 0.7 > 0.55
    CsvTable nan = parse_csv("time,v\n0,nan\n", "n");
    EXPECT_TRUE(compare_csv(nan, nan, 0, 0).ok);
    EXPECT_FALSE(compare_csv(nan, ref, 1, 1).ok);
    CsvTable s1 = parse_csv("time,s\n0,\"abc\"\n", "s"), s2 = parse_csv("time,s\n0,\"abd\"\n", "s");
    auto r = compare_csv(s1, s2, 1, 1);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message, "column \"s\": at time 0: \"abc\" vs reference \"abd\"");
}

TEST(Csv, MalformedCsvNamesTheLine) {
    try {
        parse_csv("time,a\n0,1\n0,\"open\n", "bad.csv");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "bad.csv: line 3: unterminated quoted field");
    }
}
