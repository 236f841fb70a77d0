// compare and run --expect: pass within tolerance, fail beyond it naming the first variable,
// time and size of the difference; missing columns and different time grids fail too.
#include <gtest/gtest.h>

#include "../test_support.hpp"

using namespace master_test;

namespace {

const char* kRef = "time,x,y\n0,0,1\n0.5,1,2\n1,2,3\n";

TEST(Compare, IdenticalAndWithinTolerancePass) {
    Sandbox sb;
    write_text(sb.files + "/ref.csv", kRef);
    write_text(sb.files + "/res.csv", "time,y,x,extra\n0,1,0,7\n0.5,2.0000001,1,7\n1,3,2,7\n");
    EXPECT_EQ(run_master(sb, {"compare", sb.files + "/ref.csv", sb.files + "/ref.csv"}).code, 0);
    auto r = run_master(sb, {"compare", sb.files + "/res.csv", sb.files + "/ref.csv", "--rtol", "1e-6"});
    EXPECT_EQ(r.code, 0) << r.err;
}

TEST(Compare, BeyondToleranceNamesTheFirstVariableTimeAndSize) {
    Sandbox sb;
    write_text(sb.files + "/ref.csv", kRef);
    write_text(sb.files + "/res.csv", "time,x,y\n0,0,1\n0.5,1.5,2.5\n1,2,3\n");
    auto r = run_master(sb, {"compare", sb.files + "/res.csv", sb.files + "/ref.csv", "--rtol", "0", "--atol", "0.1"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "rotorsim-master: " + sb.files + "/res.csv: column \"x\": at time 0.5: 1.5 vs reference 1 "
                     "(difference 0.5 > tolerance 0.1 = atol 0.1 + rtol 0 * |reference|) (reference " +
                         sb.files + "/ref.csv)\n");
}

TEST(Compare, MissingColumnAndDifferentGridsFail) {
    Sandbox sb;
    write_text(sb.files + "/ref.csv", kRef);
    write_text(sb.files + "/a.csv", "time,x\n0,0\n0.5,1\n1,2\n");
    write_text(sb.files + "/b.csv", "time,x,y\n0,0,1\n0.6,1,2\n1,2,3\n");
    write_text(sb.files + "/c.csv", "time,x,y\n0,0,1\n0.5,1,2\n");
    auto a = run_master(sb, {"compare", sb.files + "/a.csv", sb.files + "/ref.csv"});
    EXPECT_EQ(a.code, 1);
    EXPECT_NE(a.err.find("a.csv: column \"y\": missing (present in the reference)"), std::string::npos) << a.err;
    auto b = run_master(sb, {"compare", sb.files + "/b.csv", sb.files + "/ref.csv"});
    EXPECT_EQ(b.code, 1);
    EXPECT_NE(b.err.find("b.csv: time grid: row 2: time 0.6 vs reference 0.5"), std::string::npos) << b.err;
    auto c = run_master(sb, {"compare", sb.files + "/c.csv", sb.files + "/ref.csv"});
    EXPECT_EQ(c.code, 1);
    EXPECT_NE(c.err.find("c.csv: time grid: 2 rows, the reference has 3"), std::string::npos) << c.err;
}

TEST(Compare, MissingOrMalformedFileIsAnInputError) {
    Sandbox sb;
    write_text(sb.files + "/ref.csv", kRef);
    write_text(sb.files + "/bad.csv", "time,x\n0,1,2\n");
    auto r = run_master(sb, {"compare", sb.files + "/nope.csv", sb.files + "/ref.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "rotorsim-master: " + sb.files + "/nope.csv: cannot open file\n");
    auto b = run_master(sb, {"compare", sb.files + "/bad.csv", sb.files + "/ref.csv"});
    EXPECT_EQ(b.code, 1);
    EXPECT_EQ(b.err, "rotorsim-master: " + sb.files + "/bad.csv: line 2: 3 fields, header has 2\n");
}

TEST(Compare, RunExpectPassesAndFails) {
    Sandbox sb;
    // Reference: x = 2 t on 0, 0.5, 1 (k = 2); y = u = 0.
    write_text(sb.files + "/ref.csv", "time,x,y\n0,0,0\n0.5,1,0\n1,2,0\n");
    auto ok = run_master(sb, {"run", test_fmu("Feedthrough"), "--set", "k=2", "--step", "0.5", "-o", "out.csv",
                              "--expect", sb.files + "/ref.csv"});
    EXPECT_EQ(ok.code, 0) << ok.err;
    auto bad = run_master(sb, {"run", test_fmu("Feedthrough"), "--set", "k=2.01", "--step", "0.5", "-o", "out.csv",
                               "--expect", sb.files + "/ref.csv", "--rtol", "1e-3", "--atol", "0"});
    EXPECT_EQ(bad.code, 1);
    EXPECT_NE(bad.err.find("rotorsim-master: out.csv: column \"x\": at time 0.5: 1.005 vs reference 1 (difference "
                           "0.005 > tolerance 0.001"),
              std::string::npos)
        << bad.err;
    // Without --output the result only lives in the run's temporary folder.
    auto tmp_only = run_master(sb, {"run", test_fmu("Feedthrough"), "--set", "k=2", "--step", "0.5", "--expect",
                                    sb.files + "/ref.csv"});
    EXPECT_EQ(tmp_only.code, 0) << tmp_only.err;
    EXPECT_EQ(tmp_only.out, "");
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

}  // namespace
