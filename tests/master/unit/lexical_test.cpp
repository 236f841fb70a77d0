#include <gtest/gtest.h>

#include <cmath>

#include "master/lexical.hpp"

using namespace rotorsim::master;

TEST(Lexical, XsDoubleAcceptsSchemaFormsOnly) {
    EXPECT_EQ(parse_xs_double("1.5"), 1.5);
    EXPECT_EQ(parse_xs_double(" +1e-3 "), 1e-3);
    EXPECT_EQ(parse_xs_double(".5"), 0.5);
    EXPECT_TRUE(std::isinf(*parse_xs_double("-INF")));
    EXPECT_TRUE(std::isnan(*parse_xs_double("NaN")));
    for (const char* bad : {"", "1,5", "inf", "+INF", "0x10", "1.5abc", "nan", "++1"})
        EXPECT_FALSE(parse_xs_double(bad).has_value()) << bad;
}

TEST(Lexical, XsIntAndBoolean) {
    EXPECT_EQ(parse_xs_int("-42"), -42);
    EXPECT_EQ(parse_xs_int("+7"), 7);
    EXPECT_FALSE(parse_xs_int("1.5").has_value());
    EXPECT_FALSE(parse_xs_int("99999999999").has_value());
    EXPECT_EQ(parse_xs_boolean("1"), true);
    EXPECT_EQ(parse_xs_boolean("false"), false);
    EXPECT_FALSE(parse_xs_boolean("True").has_value());
}
