#include "libuvms/vehicle/thruster_polynomial.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "libuvms/config/config_node.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms {
namespace {

// The Girona1000 calibration, reference/girona1000/config/girona1000/
// controller_vectorial.yaml thruster_1_poly_positive / _negative, 90 N.
const std::vector<double> kPositive = {0.0473235,      0.063145,          -0.00256629,
                                       0.000052432528, -0.00000050454768, 0.000000001842152};
const std::vector<double> kNegative = {0.04997604,      0.05975017,        -0.0022952,
                                       0.0000439588388, -0.00000039543457, 0.00000000134487};

ThrusterPolynomial girona() {
  return ThrusterPolynomial({kPositive, 90.0}, {kNegative, 90.0});
}

// Power sum written out independently of the class (which uses Horner).
double powerSum(const std::vector<double>& c, double f) {
  double sum = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    sum += c[k] * std::pow(f, static_cast<double>(k));
  }
  return sum;
}

TEST(ThrusterPolynomial, EvaluatesEachBranchOnTheForceMagnitude) {
  const auto p = girona();
  EXPECT_NEAR(p.setpointForThrust(10.0), powerSum(kPositive, 10.0), 1e-15);
  EXPECT_NEAR(p.setpointForThrust(63.5), powerSum(kPositive, 63.5), 1e-14);
  EXPECT_NEAR(p.setpointForThrust(-20.0), -powerSum(kNegative, 20.0), 1e-15);
  // Forward and reverse calibrations differ.
  EXPECT_GT(std::abs(p.setpointForThrust(50.0) + p.setpointForThrust(-50.0)), 1e-3);
}

TEST(ThrusterPolynomial, LinearMapHasTheObviousInverse) {
  // setpoint = 0.1 + 0.01 F: 50 N needs 0.6; the dead band is 0.1.
  const ThrusterPolynomial p({{0.1, 0.01}, 90.0}, {{0.2, 0.005}, 80.0});
  EXPECT_DOUBLE_EQ(p.setpointForThrust(50.0), 0.6);
  EXPECT_NEAR(p.thrustForSetpoint(0.6), 50.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.setpointForThrust(-40.0), -0.4);
  EXPECT_NEAR(p.thrustForSetpoint(-0.4), -40.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.maxPositiveSetpoint(), 1.0);
  EXPECT_DOUBLE_EQ(p.maxNegativeSetpoint(), 0.6);
}

TEST(ThrusterPolynomial, RoundTripsOverTheWholeRange) {
  const auto p = girona();
  for (int i = -3600; i <= 3600; ++i) {
    const double force = 90.0 * i / 3600.0;
    EXPECT_NEAR(p.thrustForSetpoint(p.setpointForThrust(force)), force, 1e-9) << force;
  }
  // And from the setpoint side, past the dead band edge (where the setpoint
  // c0 itself means zero force) up to max thrust.
  for (int i = 1; i <= 1000; ++i) {
    const double s =
        p.positiveDeadBand() + (p.maxPositiveSetpoint() - p.positiveDeadBand()) * i / 1000.0;
    EXPECT_NEAR(p.setpointForThrust(p.thrustForSetpoint(s)), s, 1e-12) << s;
    const double r =
        p.negativeDeadBand() + (p.maxNegativeSetpoint() - p.negativeDeadBand()) * i / 1000.0;
    EXPECT_NEAR(p.setpointForThrust(p.thrustForSetpoint(-r)), -r, 1e-12) << -r;
  }
}

TEST(ThrusterPolynomial, IsMonotonicAcrossZeroAndInItsInverse) {
  const auto p = girona();
  double previous = p.setpointForThrust(-90.0);
  for (int i = -8999; i <= 9000; ++i) {
    const double s = p.setpointForThrust(i / 100.0);
    EXPECT_GT(s, previous) << i / 100.0;
    previous = s;
  }
  // The inverse is flat in the dead band and beyond max thrust, strictly
  // increasing in between.
  auto active = [&](double s) {
    return (s > p.positiveDeadBand() && s < p.maxPositiveSetpoint()) ||
           (s < -p.negativeDeadBand() && s > -p.maxNegativeSetpoint());
  };
  double previous_setpoint = -1.0;
  double previous_force = p.thrustForSetpoint(previous_setpoint);
  for (int i = -999; i <= 1000; ++i) {
    const double s = i / 1000.0;
    const double force = p.thrustForSetpoint(s);
    EXPECT_GE(force, previous_force) << s;
    if (active(s) && active(previous_setpoint) && (s > 0) == (previous_setpoint > 0)) {
      EXPECT_GT(force, previous_force) << s;
    }
    previous_setpoint = s;
    previous_force = force;
  }
}

TEST(ThrusterPolynomial, RespectsTheDeadBand) {
  const auto p = girona();
  EXPECT_DOUBLE_EQ(p.positiveDeadBand(), kPositive[0]);
  EXPECT_DOUBLE_EQ(p.negativeDeadBand(), kNegative[0]);
  EXPECT_EQ(p.setpointForThrust(0.0), 0.0);
  // Inside the band nothing pushes, on both sides (the bands differ).
  for (double s : {1e-6, 0.01, 0.03, 0.047}) {
    EXPECT_EQ(p.thrustForSetpoint(s), 0.0) << s;
  }
  for (double s : {-1e-6, -0.02, -0.0473, -0.0499}) {
    EXPECT_EQ(p.thrustForSetpoint(s), 0.0) << s;
  }
  // Just past it, a small force of the right sign.
  EXPECT_GT(p.thrustForSetpoint(kPositive[0] + 1e-4), 0.0);
  EXPECT_LT(p.thrustForSetpoint(kPositive[0] + 1e-4), 0.01);
  EXPECT_LT(p.thrustForSetpoint(-kNegative[0] - 1e-4), 0.0);
  // Any nonzero force jumps the band.
  EXPECT_NEAR(p.setpointForThrust(1e-9), kPositive[0], 1e-9);
  EXPECT_NEAR(p.setpointForThrust(-1e-9), -kNegative[0], 1e-9);
}

TEST(ThrusterPolynomial, SaturatesAtMaxThrust) {
  const auto p = girona();
  EXPECT_NEAR(p.setpointForThrust(500.0), powerSum(kPositive, 90.0), 1e-14);
  EXPECT_NEAR(p.setpointForThrust(-500.0), -powerSum(kNegative, 90.0), 1e-14);
  EXPECT_LE(p.maxPositiveSetpoint(), 1.0);
  EXPECT_DOUBLE_EQ(p.thrustForSetpoint(1.0), 90.0);
  EXPECT_DOUBLE_EQ(p.thrustForSetpoint(-1.0), -90.0);
  EXPECT_EQ(p.setpointForThrust(std::nan("")), 0.0);
  EXPECT_EQ(p.thrustForSetpoint(std::nan("")), 0.0);
}

TEST(ThrusterPolynomial, DoesNotAllocate) {
  const auto p = girona();
  double sum = 0.0;
  testing::AllocationCounter counter;
  for (int i = -100; i <= 100; ++i) {
    sum += p.thrustForSetpoint(p.setpointForThrust(0.9 * i));
  }
  EXPECT_EQ(counter.count(), 0U);
  EXPECT_NEAR(sum, 0.0, 1e-6);
}

TEST(ThrusterPolynomial, RejectsPolynomialsThatCannotBeInverted) {
  // Slope 0.02 - 0.002 F vanishes at 10 N, inside [0, 90].
  EXPECT_THROW(ThrusterPolynomial({{0.05, 0.02, -0.001}, 90.0}, {kNegative, 90.0}),
               std::invalid_argument);
  // Same polynomial is fine if its range stops before the turn.
  EXPECT_NO_THROW(ThrusterPolynomial({{0.05, 0.02, -0.001}, 9.0}, {kNegative, 90.0}));
  EXPECT_THROW(ThrusterPolynomial({{0.05, 0.02}, 90.0}, {kNegative, 90.0}),
               std::invalid_argument);  // reaches 1.85 > 1
  EXPECT_THROW(ThrusterPolynomial({{1.0, 0.001}, 1.0}, {kNegative, 90.0}),
               std::invalid_argument);  // dead band 1
  EXPECT_THROW(ThrusterPolynomial({{0.05}, 90.0}, {kNegative, 90.0}), std::invalid_argument);
  EXPECT_THROW(ThrusterPolynomial({kPositive, 0.0}, {kNegative, 90.0}), std::invalid_argument);
  EXPECT_THROW(ThrusterPolynomial({kPositive, 90.0}, {{0.05, -0.01}, 90.0}), std::invalid_argument);
}

std::string errorOf(const std::string& yaml) {
  try {
    ThrusterPolynomial::fromConfig(ConfigNode::parse(yaml, "poly.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ThrusterPolynomial, ConfigErrorsNameFileLineAndKey) {
  const std::string good_negative = "negative: {coefficients: [0.05, 0.01], max_thrust: 90}\n";
  const auto non_monotonic = errorOf(
      good_negative + "positive:\n  coefficients: [0.05, 0.02, -0.001]\n  max_thrust: 90\n");
  EXPECT_NE(non_monotonic.find("poly.yaml:3:"), std::string::npos) << non_monotonic;
  EXPECT_NE(non_monotonic.find("positive"), std::string::npos) << non_monotonic;
  EXPECT_NE(non_monotonic.find("not strictly increasing"), std::string::npos) << non_monotonic;

  const auto unknown =
      errorOf(good_negative + "positive: {coefficients: [0.05, 0.01], max_thrust: 90, gain: 2}\n");
  EXPECT_NE(unknown.find("poly.yaml:2:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown key 'gain'"), std::string::npos) << unknown;

  const auto missing = errorOf(good_negative);
  EXPECT_NE(missing.find("missing required key 'positive'"), std::string::npos) << missing;

  const auto bad_number =
      errorOf(good_negative + "positive: {coefficients: [0.05, abc], max_thrust: 90}\n");
  EXPECT_NE(bad_number.find("poly.yaml:2:"), std::string::npos) << bad_number;
  EXPECT_NE(bad_number.find("positive.coefficients[1]"), std::string::npos) << bad_number;
}

}  // namespace
}  // namespace uvms
