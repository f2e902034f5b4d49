// Study sampling (studies/sampling.hpp) and study file checks (study_spec.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "cvm/studies/sampling.hpp"
#include "cvm/studies/study_spec.hpp"

namespace CVM_TEST_NS {

using cvm::studies::Design;
using cvm::studies::Parameter;
using cvm::studies::Sampling;
using cvm::studies::SamplingMethod;

Parameter ranged(const std::string& name, double lo, double hi, int levels = 0) {
  Parameter p;
  p.name = name;
  p.lower = lo;
  p.upper = hi;
  p.levels = levels;
  return p;
}

Parameter listed(const std::string& name, std::vector<double> v) {
  Parameter p;
  p.name = name;
  p.values = std::move(v);
  return p;
}

TEST(StudySampling, GridIsTheFullFactorialLastParameterFastest) {
  const Design d({ranged("k", 1.0, 5.0, 5), listed("b", {10, 20}), listed("v", {60, 80, 100})}, Sampling{});
  ASSERT_EQ(d.size(), 30u);  // 5 x 2 x 3
  EXPECT_EQ(d.variant(0), (std::vector<double>{1, 10, 60}));
  EXPECT_EQ(d.variant(1), (std::vector<double>{1, 10, 80}));
  EXPECT_EQ(d.variant(3), (std::vector<double>{1, 20, 60}));
  EXPECT_EQ(d.variant(29), (std::vector<double>{5, 20, 100}));
  std::set<std::vector<double>> all;
  for (std::size_t i = 0; i < d.size(); ++i) all.insert(d.variant(i));
  EXPECT_EQ(all.size(), 30u);  // every combination once
}

TEST(StudySampling, ListZipsAndRefusesUnequalLengths) {
  Sampling s;
  s.method = SamplingMethod::List;
  const Design d({listed("k", {1, 2, 3}), listed("b", {4, 5, 6})}, s);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d.variant(2), (std::vector<double>{3, 6}));
  EXPECT_THROW(Design({listed("k", {1, 2, 3}), listed("b", {4, 5})}, s), cvm::studies::StudyError);
}

TEST(StudySampling, LatinHypercubeHasOnePointInEveryStratumOfEveryParameter) {
  Sampling s;
  s.method = SamplingMethod::Lhs;
  s.samples = 50;
  s.seed = 7;
  const Design d({ranged("k", 10.0, 20.0), ranged("b", -1.0, 1.0), ranged("g", 0.0, 0.1)}, s);
  ASSERT_EQ(d.size(), 50u);
  const double lo[3] = {10.0, -1.0, 0.0}, hi[3] = {20.0, 1.0, 0.1};
  for (std::size_t j = 0; j < 3; ++j) {
    std::vector<int> count(50, 0);
    for (std::size_t i = 0; i < 50; ++i) {
      const double x = (d.variant(i)[j] - lo[j]) / (hi[j] - lo[j]);
      ASSERT_GE(x, 0.0);
      ASSERT_LT(x, 1.0);
      ++count[static_cast<std::size_t>(x * 50)];
    }
    EXPECT_TRUE(std::all_of(count.begin(), count.end(), [](int c) { return c == 1; })) << "parameter " << j;
  }
}

TEST(StudySampling, LatinHypercubeIsReproducibleBySeed) {
  Sampling s;
  s.method = SamplingMethod::Lhs;
  s.samples = 20;
  s.seed = 42;
  const std::vector<Parameter> p{ranged("k", 0.0, 1.0), ranged("b", 0.0, 1.0)};
  const Design a(p, s), b(p, s);
  s.seed = 43;
  const Design c(p, s);
  bool differs = false;
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(a.variant(i), b.variant(i));
    differs |= a.variant(i) != c.variant(i);
  }
  EXPECT_TRUE(differs);
}

TEST(StudySpec, ReadsParametersSamplingAndResponses) {
  const auto spec = cvm::studies::parse_study(R"(
[study]
name = "s1"
base = "deck.bdf"
[[parameter]]
name = "k3"
card = "pbush"
id = 501
field = "K3"
values = [1.0, 2.0]
[[parameter]]
name = "G"
card = "PARAM"
lower = 0.0
upper = 0.1
levels = 3
[[parameter]]
name = "v"
speed = "m/s"
values = [20]
[sampling]
method = "grid"
[[response]]
name = "a"
type = "frf_rms"
grid = 7
component = 3
band = [6, 9]
)", "/tmp/x/study.toml");
  EXPECT_EQ(spec.base, "/tmp/x/deck.bdf");
  ASSERT_EQ(spec.parameters.size(), 3u);
  EXPECT_EQ(spec.parameters[0].address(), "PBUSH 501 K3");
  EXPECT_EQ(spec.parameters[1].address(), "PARAM G");
  EXPECT_DOUBLE_EQ(spec.parameters[2].speed_scale, 3.6);
  EXPECT_EQ(Design(spec.parameters, spec.sampling).size(), 6u);
  EXPECT_DOUBLE_EQ(spec.responses[0].f2, 9.0);
}

TEST(StudySpec, ErrorsNameTheFileLineAndKey) {
  try {
    cvm::studies::parse_study("[study]\nname = \"s\"\nbase = \"d.bdf\"\n[[parameter]]\nname = \"k\"\ncard = \"PBUSH\"\n"
                              "id = 5\nfield = \"K3\"\n[[response]]\nname = \"r\"\ntype = \"peak\"\n",
                              "st.toml");
    FAIL() << "no error";
  } catch (const cvm::studies::StudyError& e) {
    // No values: the parameter is the first problem found.
    EXPECT_NE(std::string(e.what()).find("st.toml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("parameter[1].values"), std::string::npos) << e.what();
  }
}

}  // namespace CVM_TEST_NS
