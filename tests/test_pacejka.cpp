// Pacejka magic formula against the closed forms of spec section 2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gear_dynamics/pacejka.hpp"
#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/param_check.hpp"

namespace lgsim {
namespace {

struct Row {
  const char* name;
  double peak_slip;   // spec 2 table
  double mu_locked;   // spec 2 table
};

class NamedRunway : public ::testing::TestWithParam<Row> {};

TEST_P(NamedRunway, PeakSlipAndValueMatchTheClosedForm) {
  PacejkaCoefficients c;
  ASSERT_TRUE(findNamedCondition(GetParam().name, c));
  // lambda* = tan(pi / (2C)) / B, where C atan(B lambda) = pi/2 and sin = 1: mu(lambda*) = D.
  EXPECT_NEAR(c.peakSlip(), std::tan(std::numbers::pi / (2 * c.C)) / c.B, 1e-15);
  EXPECT_NEAR(c.peakSlip(), GetParam().peak_slip, 5e-5);  // table gives 4 digits
  EXPECT_NEAR(c.mu(c.peakSlip()), c.D, 1e-12);
  EXPECT_NEAR(c.dMuDSlip(c.peakSlip()), 0.0, 1e-9);
  // It is a maximum: lower on both sides.
  EXPECT_LT(c.mu(c.peakSlip() - 0.01), c.D);
  EXPECT_LT(c.mu(c.peakSlip() + 0.01), c.D);
  EXPECT_NEAR(c.mu(1.0), GetParam().mu_locked, 5e-4);
}

INSTANTIATE_TEST_SUITE_P(Spec2Table, NamedRunway,
                         ::testing::Values(Row{"dry", 0.1170, 0.596}, Row{"wet", 0.1200, 0.085},
                                           Row{"ice", 0.1300, 0.030}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Pacejka, DerivativeMatchesFiniteDifference) {
  PacejkaCoefficients c;
  ASSERT_TRUE(findNamedCondition("wet", c));
  for (double s : {0.01, 0.05, 0.2, 0.6}) {
    const double d = 1e-6;
    EXPECT_NEAR(c.dMuDSlip(s), (c.mu(s + d) - c.mu(s - d)) / (2 * d), 1e-6);
  }
}

TEST(Pacejka, UnknownConditionIsNotFound) {
  PacejkaCoefficients c;
  EXPECT_FALSE(findNamedCondition("snow", c));
}

TEST(Pacejka, ValidateRejectsAShapeWithoutAPeak) {
  PacejkaCoefficients c{10.0, 0.9, 0.5};
  EXPECT_THROW(c.validate(), FieldRangeError);
}

TEST(TireSlip, RegularisedBelowOneMetrePerSecond) {
  // A locked wheel has slip 1 at any speed above the floor; at rest the slip stays finite.
  EXPECT_DOUBLE_EQ(kinematicSlip(30.0, 0.0, 0.35), 1.0);
  EXPECT_DOUBLE_EQ(kinematicSlip(0.5, 0.0, 0.35), 0.5);
  EXPECT_DOUBLE_EQ(kinematicSlip(0.0, 0.0, 0.35), 0.0);
  EXPECT_DOUBLE_EQ(kinematicSlip(20.0, 20.0 / 0.35, 0.35), 0.0);
}

TEST(TireSlip, RelaxedSlipSettlesOnTheKinematicSlip) {
  const double v = 40.0, omega = 0.9 * v / 0.35;
  const double kappa = kinematicSlip(v, omega, 0.35);
  EXPECT_NEAR(relaxedSlipRate(kappa, v, omega, 0.35, 0.25), 0.0, 1e-12);
  EXPECT_GT(relaxedSlipRate(0.0, v, omega, 0.35, 0.25), 0.0);
}

}  // namespace
}  // namespace lgsim
