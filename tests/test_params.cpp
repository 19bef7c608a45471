// Profiles, overrides, files and validation.
#include <gtest/gtest.h>

#include <fstream>

#include "golden/params.hpp"
#include "tests/common/scratch_dir.hpp"

using namespace mppi;

TEST(Params, Profiles) {
  const Params p = profile("paper");
  EXPECT_EQ(p.K, 512);
  EXPECT_EQ(p.N, 16);
  EXPECT_DOUBLE_EQ(p.gamma(), 2.0);
  EXPECT_NEAR(p.sigma(0), 0.27386127875258304, 1e-15);
  EXPECT_NEAR(p.sigma(1), 1.4142135623730951, 1e-15);
  EXPECT_EQ(profile("large").K, 2048);
  EXPECT_EQ(profile("large").N, 32);
  EXPECT_EQ(profile("ci").K, 64);
  EXPECT_EQ(profile("ci").N, 8);
  EXPECT_THROW(profile("fast"), std::invalid_argument);
}

TEST(Params, OverridesRoundTrip) {
  Params p = profile("paper");
  apply_override(p, "K=128");
  apply_override(p, "Q=1,2,3,4.5");
  apply_override(p, "smoothing=sg");
  apply_override(p, "control_cost=R");
  apply_override(p, " lambda = 50 ");
  EXPECT_EQ(p.K, 128);
  EXPECT_EQ(p.Q[3], 4.5);
  EXPECT_EQ(p.smoothing, Smoothing::kSavitzkyGolay);
  EXPECT_EQ(p.control_cost, ControlCost::kPaperR);
  EXPECT_EQ(p.lambda, 50.0);
  Params q = profile("ci");
  for (const auto& a : to_assignments(p)) apply_override(q, a);
  EXPECT_EQ(to_assignments(q), to_assignments(p));
}

TEST(Params, BadOverridesNameTheKey) {
  Params p = profile("paper");
  auto message = [&](const std::string& a) {
    try {
      apply_override(p, a);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("bogus=1").find("bogus"), std::string::npos);
  EXPECT_NE(message("K=abc").find("'K'"), std::string::npos);
  EXPECT_NE(message("lambda=nan").find("'lambda'"), std::string::npos);
  EXPECT_NE(message("Q=1,2,3").find("'Q'"), std::string::npos);
  EXPECT_NE(message("Q=1,2,3,4,5").find("'Q'"), std::string::npos);
  EXPECT_NE(message("K").find("key=value"), std::string::npos);
  EXPECT_NE(message("seed=-1").find("'seed'"), std::string::npos);
}

TEST(Params, ValidationRejectsOutOfRange) {
  auto invalid = [](const std::string& a) {
    Params p = profile("paper");
    apply_override(p, a);
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("valid");
  };
  EXPECT_NE(invalid("N=0").find("'N'"), std::string::npos);
  EXPECT_NE(invalid("K=0").find("'K'"), std::string::npos);
  EXPECT_NE(invalid("lambda=-1").find("'lambda'"), std::string::npos);
  EXPECT_NE(invalid("dt=0").find("'dt'"), std::string::npos);
  EXPECT_NE(invalid("sigma_var=0,1").find("sigma_var"), std::string::npos);
  EXPECT_EQ(invalid("K=100"), "valid");
}

TEST(Params, FileErrorsNameFileAndLine) {
  const std::string path = testing_support::scratch_file("params_bad.txt");
  {
    std::ofstream f(path);
    f << "# comment\nK = 256\n\nlambda = x\n";
  }
  Params p = profile("paper");
  try {
    apply_override_file(p, path);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":4:"), std::string::npos) << e.what();
  }
  EXPECT_EQ(p.K, 256);
  EXPECT_THROW(apply_override_file(p, path + ".missing"), std::invalid_argument);
}
