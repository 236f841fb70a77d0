// The pieces of `rotorsim-master sweep`: the expression language of metrics and verdicts, the
// metrics over a result CSV (against values worked out by hand), the variants of a grid, a table
// and Monte Carlo samples, and the counter-based generator behind the samples.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "master/model_description.hpp"
#include "master/sweep/expression.hpp"
#include "master/sweep/metrics.hpp"
#include "master/sweep/variants.hpp"
#include "../test_support.hpp"

using namespace rotorsim::master;
using namespace rotorsim::master::sweep;

namespace {

double eval(const std::string& text, const std::vector<double>& values = {}) {
    Expression e = Expression::parse(text, "test");
    EXPECT_EQ(e.names().size(), values.size()) << text;
    return e.evaluate(values.data());
}

std::string plan_error(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(SweepExpression, PrecedenceAndAssociativity) {
    EXPECT_EQ(eval("1 + 2 * 3"), 7);
    EXPECT_EQ(eval("(1 + 2) * 3"), 9);
    EXPECT_EQ(eval("2 ^ 3 ^ 2"), 512);  // right-associative
    EXPECT_EQ(eval("-2 ^ 2"), -4);       // -(2^2), as in mathematics
    EXPECT_EQ(eval("2 ^ -1"), 0.5);
    EXPECT_EQ(eval("10 - 4 - 3"), 3);    // left-associative
    EXPECT_EQ(eval("12 / 3 / 2"), 2);
    EXPECT_EQ(eval("1.5e3 + .5"), 1500.5);
    EXPECT_EQ(eval("1 < 2 and 3 >= 3 and not 0"), 1);
    EXPECT_EQ(eval("1 > 2 or 2 != 2"), 0);
    EXPECT_EQ(eval("1 < 2 && !(2 == 3) || 0"), 1);
}

TEST(SweepExpression, FunctionsAndNames) {
    EXPECT_NEAR(eval("hypot(a.x - b.x, a.y - b.y)", {4, 1, 5, 1}), std::hypot(3.0, 4.0), 1e-15);
    Expression e = Expression::parse("deg(heli.roll) + `odd name` + x[1,2] + heli.roll", "test");
    ASSERT_EQ(e.names(), (std::vector<std::string>{"heli.roll", "odd name", "x[1,2]"}));
    double v[] = {M_PI / 2, 1, 2};
    EXPECT_NEAR(e.evaluate(v), 90 + 1 + 2 + M_PI / 2, 1e-12);
    EXPECT_NEAR(eval("atan2(1, 1)"), M_PI / 4, 1e-15);
    EXPECT_EQ(eval("min(3, 2) + max(3, 2) + abs(-1)"), 6);
    EXPECT_EQ(eval("isnan(x)", {NAN}), 1);
}

TEST(SweepExpression, NanComparesFalseAndPropagates) {
    EXPECT_EQ(eval("x < 1", {NAN}), 0);
    EXPECT_EQ(eval("x > 1", {NAN}), 0);
    EXPECT_EQ(eval("x != 1", {NAN}), 0);
    EXPECT_EQ(eval("not (x < 1)", {NAN}), 1);  // so write limits as "x < limit", not "not (x >= limit)"
    EXPECT_TRUE(std::isnan(eval("min(x, 1)", {NAN})));
    EXPECT_EQ(eval("x and 1", {NAN}), 0);
}

TEST(SweepExpression, ErrorsNameTheColumn) {
    EXPECT_NE(plan_error([] { Expression::parse("1 +", "--pass"); }).find("at column 4"), std::string::npos);
    EXPECT_NE(plan_error([] { Expression::parse("(1", "--pass"); }).find("missing ')'"), std::string::npos);
    EXPECT_NE(plan_error([] { Expression::parse("median(x)", "--pass"); }).find("unknown function median"),
              std::string::npos);
    EXPECT_NE(plan_error([] { Expression::parse("hypot(1)", "--pass"); }).find("takes 2 arguments"), std::string::npos);
    EXPECT_NE(plan_error([] { Expression::parse("1 < 2 < 3", "--pass"); }).find("unexpected '<'"), std::string::npos);
    EXPECT_NE(plan_error([] { Expression::parse("", "--pass"); }).find("empty"), std::string::npos);
    EXPECT_NE(plan_error([] { Expression::parse("a $ b", "--pass"); }).find("--pass: \"a $ b\""), std::string::npos);
}

TEST(SweepMetrics, ValuesOfAHandWorkedResult) {
    master_test::Sandbox sb;
    const std::string path = sb.files + "/r.csv";
    // y = 2t on t = 0, 0.5, 1, 1.5, 2. The trapezoidal rule is exact for the mean of a linear
    // signal (2); for y^2 = 0, 1, 4, 9, 16 it gives 0.5 (0/2 + 1 + 4 + 9 + 16/2) / 2 = 5.5, so the
    // rms is sqrt(5.5) (the exact integral would give 16/3: the rule is what is documented).
    // c marks contact from t = 1.5; z has a NaN and an inf; s is a quoted text column.
    master_test::write_text(path,
                            "time,y,c,z,s\n"
                            "0,0,0,1,\"a,b\"\n"
                            "0.5,1,0,nan,x\n"
                            "1,2,0,2,x\n"
                            "1.5,3,5,inf,x\n"
                            "2,4,5,3,x\n");
    std::vector<Metric> m;
    for (const char* spec : {"i=initial(y)", "f=final(y)", "lo=min(y - 1)", "hi=max(y)", "mean=mean(y)",
                             "rms=rms(y)", "w=when(y, c > 0)", "b=before(y, c > 0)", "t=time_when(c > 0)",
                             "never=time_when(c > 10)", "nf=count_nonfinite()", "zmax=max(z)"})
        m.push_back(parse_metric(spec));
    auto v = compute_metrics(m, path);
    ASSERT_EQ(v.size(), m.size());
    EXPECT_EQ(v[0], 0);
    EXPECT_EQ(v[1], 4);
    EXPECT_EQ(v[2], -1);
    EXPECT_EQ(v[3], 4);
    EXPECT_DOUBLE_EQ(v[4], 2);
    EXPECT_DOUBLE_EQ(v[5], std::sqrt(5.5));
    EXPECT_EQ(v[6], 3);
    EXPECT_EQ(v[7], 2);
    EXPECT_EQ(v[8], 1.5);
    EXPECT_TRUE(std::isnan(v[9]));
    EXPECT_EQ(v[10], 2);
    EXPECT_TRUE(std::isnan(v[11]));  // a NaN in the signal must not vanish inside max()
}

TEST(SweepMetrics, DeclarationErrors) {
    EXPECT_NE(plan_error([] { parse_metric("nothing"); }).find("NAME=FUNCTION"), std::string::npos);
    EXPECT_NE(plan_error([] { parse_metric("a b=final(x)"); }).find("letters, digits"), std::string::npos);
    EXPECT_NE(plan_error([] { parse_metric("a=when(x)"); }).find("takes 2 arguments"), std::string::npos);
    EXPECT_NE(plan_error([] { parse_metric("a=final(x, y)"); }).find("takes 1 argument"), std::string::npos);
    EXPECT_NE(plan_error([] { parse_metric("a=mode(x)"); }).find("unknown function \"mode\""), std::string::npos);
    master_test::Sandbox sb;
    master_test::write_text(sb.files + "/r.csv", "time,y\n0,1\n");
    std::vector<Metric> m{parse_metric("a=final(q)")};
    EXPECT_NE(plan_error([&] { compute_metrics(m, sb.files + "/r.csv"); }).find("no column \"q\""), std::string::npos);
}

TEST(SweepVariants, GridOrderAndRanges) {
    SweepPlanSpec spec;
    spec.vary = {"a=1,2", "b=0:0.25:1", "c=-1:1"};
    SweepPlan p(spec);
    ASSERT_EQ(p.size(), 2u * 5u * 3u);
    EXPECT_EQ(p.names(), (std::vector<std::string>{"a", "b", "c"}));
    // The first --vary slowest, the last fastest.
    EXPECT_EQ(p.run(0).values, (std::vector<std::string>{"1", "0", "-1"}));
    EXPECT_EQ(p.run(1).values, (std::vector<std::string>{"1", "0", "0"}));
    EXPECT_EQ(p.run(3).values, (std::vector<std::string>{"1", "0.25", "-1"}));
    EXPECT_EQ(p.run(29).values, (std::vector<std::string>{"2", "1", "1"}));
    // lo + i*step, never accumulated: 0.1*3 is 0.30000000000000004, the tenth point exactly 1.
    SweepPlanSpec s2;
    s2.vary = {"x=0:0.1:1"};
    SweepPlan q(s2);
    ASSERT_EQ(q.size(), 11u);
    EXPECT_EQ(q.run(10).values[0], "1");
}

TEST(SweepVariants, TableRowsLabelsAndEmptyCells) {
    master_test::Sandbox sb;
    master_test::write_text(sb.files + "/t.csv", "run,label,m,\"k\",status\n7,\"heavy, slow\",8000,,ok\n8,light,4500,2,ok\n");
    SweepPlanSpec spec;
    spec.table = sb.files + "/t.csv";
    spec.vary = {"z=1,2"};
    SweepPlan p(spec);
    ASSERT_EQ(p.size(), 4u);
    EXPECT_EQ(p.names(), (std::vector<std::string>{"m", "k", "z"}));
    EXPECT_TRUE(p.has_labels());
    EXPECT_EQ(p.run(1).label, "heavy, slow");
    EXPECT_EQ(p.run(1).values, (std::vector<std::string>{"8000", "", "2"}));
    EXPECT_EQ(p.run(2).values, (std::vector<std::string>{"4500", "2", "1"}));
}

TEST(SweepVariants, MonteCarloDependsOnSeedAndIndexOnly) {
    SweepPlanSpec spec;
    spec.vary = {"s=0:2"};
    spec.samples = 4;
    spec.seed = 99;
    spec.dists = {"u=uniform(-1,1)", "n=normal(10,2)", "l=list(a,b,c)"};
    spec.seed_params = {"seed"};
    SweepPlan p(spec);
    ASSERT_EQ(p.size(), 12u);
    SweepPlan again(spec);
    std::set<std::string> seeds;
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_EQ(p.run(i).values, again.run(i).values);
        EXPECT_EQ(p.run(i).values[0], std::to_string(i / 4));
        seeds.insert(p.run(i).values[4]);
        long seed = std::stol(p.run(i).values[4]);
        EXPECT_GE(seed, 1);
        EXPECT_LE(seed, 2147483647L);
    }
    EXPECT_EQ(seeds.size(), 12u);
    spec.seed = 100;
    EXPECT_NE(SweepPlan(spec).run(5).values, p.run(5).values);
}

TEST(SweepVariants, GeneratorMoments) {
    // 200000 draws from run indices 0..199999 (one each, as the sweep uses them): the uniform's
    // mean 1/2 and variance 1/12, the normal's mean 0 and variance 1, within 5 standard errors.
    const int n = 200000;
    double su = 0, su2 = 0, sn = 0, sn2 = 0;
    for (int i = 0; i < n; ++i) {
        RunRandom r(7, static_cast<std::uint64_t>(i));
        double u = r.uniform01(), z = r.standard_normal();
        su += u, su2 += u * u, sn += z, sn2 += z * z;
    }
    const double mu = su / n, vu = su2 / n - mu * mu, mz = sn / n, vz = sn2 / n - mz * mz;
    EXPECT_NEAR(mu, 0.5, 5 * std::sqrt(1.0 / 12 / n));
    EXPECT_NEAR(vu, 1.0 / 12, 5 * std::sqrt(1.0 / 180 / n));  // var of u^2-based estimator: 1/180
    EXPECT_NEAR(mz, 0.0, 5 * std::sqrt(1.0 / n));
    EXPECT_NEAR(vz, 1.0, 5 * std::sqrt(2.0 / n));
}

TEST(SweepVariants, Errors) {
    auto err = [](SweepPlanSpec s) { return plan_error([&] { SweepPlan p(s); }); };
    SweepPlanSpec s;
    EXPECT_NE(err(s).find("nothing to vary"), std::string::npos);
    s.vary = {"a=1,2", "a=3"};
    EXPECT_NE(err(s).find("varied twice"), std::string::npos);
    s.vary = {"a=1:2:x"};
    EXPECT_NE(err(s).find("not a finite number"), std::string::npos);
    s.vary = {"a=1,,2"};
    EXPECT_NE(err(s).find("empty value"), std::string::npos);
    s.vary = {"=1"};
    EXPECT_NE(err(s).find("NAME="), std::string::npos);
    s.vary = {};
    s.samples = 3;
    s.dists = {"a=gamma(1,2)"};
    EXPECT_NE(err(s).find("unknown distribution"), std::string::npos);
    s.dists = {"a=normal(1,-2)"};
    EXPECT_NE(err(s).find("sd >= 0"), std::string::npos);
}
