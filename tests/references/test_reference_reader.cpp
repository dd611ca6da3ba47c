// SPDX-License-Identifier: BSD-3-Clause
// References read from scenario YAML with the strict reader.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/references/reference_reader.h"
#include "glidetrack/references/waypoints.h"

using namespace glidetrack;

namespace {

std::unique_ptr<Reference> read(const std::string& yaml) {
  return read_reference(ConfigNode::parse(yaml, "test.yaml").at("reference"));
}

// The error raised for yaml, or a ConfigError saying none was raised.
ConfigError error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const ConfigError& e) {
    return e;
  }
  return ConfigError("none", 0, "none", "no error raised");
}

double max_difference(const Reference& a, const Reference& b) {
  double worst = 0.0;
  for (double t = 0.0; t <= 600.0; t += 2.9) {
    const ReferenceSample sa = a.sample(t), sb = b.sample(t);
    worst = std::max({worst, (sa.P - sb.P).norm(), (sa.P_dot - sb.P_dot).norm(), (sa.P_ddot - sb.P_ddot).norm()});
  }
  return worst;
}

}  // namespace

TEST(ReferenceReader, NamedTypesGiveTheNamedReferences) {
  for (const std::string& name : named_reference_names()) {
    const auto ref = read("reference:\n  type: " + name + "\n");
    ASSERT_NE(ref, nullptr);
    EXPECT_EQ(ref->name(), name);
    EXPECT_EQ(max_difference(*ref, *make_named_reference(name)), 0.0) << name;
  }
}

TEST(ReferenceReader, SinusoidalFamilyWithTheSawtoothConstantsIsTheSawtooth) {
  const auto ref = read(
      "reference:\n"
      "  type: sinusoidal\n"
      "  name: my_sawtooth\n"
      "  x: {rate: 0.03}\n"
      "  y: {offset: 1}\n"
      "  z: {offset: 2, cos: -1, omega: 0.034906585039886591}\n"
      "  theta: {sin: -0.69813170079773182, omega: 0.034906585039886591}\n");
  EXPECT_EQ(ref->name(), "my_sawtooth");
  EXPECT_LT(max_difference(*ref, sawtooth_reference()), 1e-15);
}

TEST(ReferenceReader, LinearAndLissajousFamiliesReproduceThePaperReferences) {
  const auto lin = read(
      "reference:\n  type: linear\n  p0: [3, 1.5, 0]\n  velocity: [0.02, 0.02, 0.03]\n  theta: -0.78539816339744831\n");
  EXPECT_LT(max_difference(*lin, linear_glide_reference()), 1e-15);
  const auto fig8 = read(
      "reference:\n  type: lissajous\n  centre: [0, 0]\n  amplitude: [-1.5, -1.2]\n"
      "  omega: 0.011635528346628864\n  phase: 0.78539816339744831\n"
      "  z: {offset: 0.35, cos: -0.15, omega: 0.083775804095727821}\n"
      "  theta: {sin: -0.61086523819801535, omega: 0.083775804095727821}\n");
  EXPECT_LT(max_difference(*fig8, eq22_reference()), 1e-14);
}

TEST(ReferenceReader, WaypointsWithEndConditions) {
  const auto ref = read(
      "reference:\n"
      "  type: waypoints\n"
      "  end_condition: natural\n"
      "  points:\n"
      "    - [0, 0, 0, 0.5, 0]\n"
      "    - [30, 1, 0.5, 1.0, -0.3]\n"
      "    - [60, 2, 0, 0.5, 0.3]\n");
  const auto* w = dynamic_cast<const WaypointReference*>(ref.get());
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->points().size(), 3u);
  EXPECT_EQ(w->end_conditions().kind, SplineEnd::kNatural);
  EXPECT_NEAR(ref->sample(30.0).P[3], -0.3, 1e-15);  // radians in the file, radians in code

  const auto clamped = read(
      "reference:\n  type: waypoints\n  start_velocity: [0.1, 0, 0.02, 0]\n"
      "  points: [[0, 0, 0, 0, 0], [10, 1, 0, 0.2, 0]]\n");
  EXPECT_NEAR(clamped->sample(0.0).P_dot[0], 0.1, 1e-15);
  EXPECT_NEAR(clamped->sample(10.0).P_dot[0], 0.0, 1e-15);
}

TEST(ReferenceReader, WaypointTimesNotIncreasingNameTheRow) {
  const ConfigError e = error_of(
      "reference:\n"
      "  type: waypoints\n"
      "  points:\n"
      "    - [0, 0, 0, 0, 0]\n"
      "    - [10, 1, 0, 0, 0]\n"
      "    - [10, 2, 0, 0, 0]\n");
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.key_path(), "reference.points[2][0]");
  EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos) << e.what();
}

TEST(ReferenceReader, FewerThanTwoWaypointsAreRejected) {
  const ConfigError e = error_of("reference:\n  type: waypoints\n  points: [[0, 0, 0, 0, 0]]\n");
  EXPECT_EQ(e.key_path(), "reference.points");
  EXPECT_NE(std::string(e.what()).find("at least 2"), std::string::npos) << e.what();
  EXPECT_EQ(error_of("reference:\n  type: waypoints\n  points: []\n").key_path(), "reference.points");
}

TEST(ReferenceReader, PitchAtOrBeyondVerticalIsRejected) {
  // At a waypoint (file angles are radians: 1.6 rad > pi/2)
  ConfigError e = error_of("reference:\n  type: waypoints\n  points: [[0, 0, 0, 0, 0], [10, 1, 0, 0, 1.6]]\n");
  EXPECT_EQ(e.key_path(), "reference.points[1][4]");
  // Between waypoints, by spline overshoot
  e = error_of(
      "reference:\n  type: waypoints\n  end_condition: natural\n"
      "  points: [[0, 0, 0, 0, 0], [1, 0, 0, 0, 1.5], [2, 0, 0, 0, 1.5], [3, 0, 0, 0, 0]]\n");
  EXPECT_EQ(e.key_path(), "reference.points");
  EXPECT_NE(std::string(e.what()).find("pi/2"), std::string::npos) << e.what();
  // On a sinusoidal pitch, and on a linear glide
  e = error_of("reference:\n  type: sinusoidal\n  theta: {offset: -1, sin: 0.6, omega: 0.1}\n");
  EXPECT_EQ(e.key_path(), "reference.theta");
  e = error_of("reference:\n  type: linear\n  p0: [0, 0, 0]\n  velocity: [0, 0, 0.1]\n  theta: -1.5707963267948966\n");
  EXPECT_EQ(e.key_path(), "reference.theta");
}

TEST(ReferenceReader, MalformedInputIsAConfigError) {
  // Unknown type
  EXPECT_EQ(error_of("reference:\n  type: fig8\n").key_path(), "reference.type");
  // Named types take no parameters
  EXPECT_EQ(error_of("reference:\n  type: eq21\n  omega: 1\n").key_path(), "reference.omega");
  // Unknown axis key (a typo)
  EXPECT_EQ(error_of("reference:\n  type: sinusoidal\n  z: {ofset: 1}\n").key_path(), "reference.z.ofset");
  // A waypoint row of the wrong length
  EXPECT_EQ(error_of("reference:\n  type: waypoints\n  points: [[0, 0, 0, 0], [1, 0, 0, 0, 0]]\n").key_path(),
            "reference.points[0]");
  // A non-number
  EXPECT_EQ(error_of("reference:\n  type: waypoints\n  points: [[0, 0, 0, 0, 0], [1, a, 0, 0, 0]]\n").key_path(),
            "reference.points[1][1]");
  // End velocities make no sense for natural ends
  EXPECT_EQ(error_of("reference:\n  type: waypoints\n  end_condition: natural\n  end_velocity: [0, 0, 0, 0]\n"
                     "  points: [[0, 0, 0, 0, 0], [1, 0, 0, 0, 0]]\n")
                .key_path(),
            "reference.end_velocity");
  // Negative frequency; missing required key
  EXPECT_EQ(error_of("reference:\n  type: sinusoidal\n  x: {omega: -1}\n").key_path(), "reference.x.omega");
  EXPECT_EQ(error_of("reference:\n  type: linear\n  p0: [0, 0, 0]\n  theta: 0\n").key_path(), "reference.velocity");
}

TEST(ReferenceReader, RadiansAreNotDegrees) {
  // 20 (read as radians) is far beyond pi/2: a file written in degrees is rejected, not misread
  EXPECT_NO_THROW(read("reference:\n  type: sinusoidal\n  theta: {sin: -0.349, omega: 0.1}\n"));
  EXPECT_THROW(read("reference:\n  type: sinusoidal\n  theta: {sin: -20, omega: 0.1}\n"), ConfigError);
}

TEST(ReferenceReader, NumbersBeyondTheirBoundsAreRefusedAtTheirKey) {
  // Each of these ran to a "completed" run with NaN or infinity in its log.
  struct Case {
    const char* yaml;
    const char* key;
    const char* what;
  };
  const Case cases[] = {
      {"reference:\n  type: waypoints\n  points:\n    - [0, 0, 0, 0, 0]\n    - [1e-300, 1, 0, 0, 0]\n",
       "reference.points[1][0]", "at least 1e-06 s apart"},
      {"reference:\n  type: waypoints\n  points:\n    - [0, 0, 0, 0, 0]\n    - [10, 1e300, 0, 0, 0]\n",
       "reference.points[1][1]", "at most 1000000 m"},
      {"reference:\n  type: waypoints\n  points:\n    - [0, 0, 0, 0, 0]\n    - [1e10, 1, 0, 0, 0]\n",
       "reference.points[1][0]", "expected a time of magnitude at most"},
      {"reference:\n  type: sinusoidal\n  z: {offset: 1e308}\n", "reference.z.offset", "at most 1000000 m"},
      {"reference:\n  type: sinusoidal\n  x: {rate: 1e3}\n", "reference.x.rate", "at most 100 m/s"},
      {"reference:\n  type: sinusoidal\n  x: {sin: 1, omega: 1e5}\n", "reference.x.omega", "at most 1000 rad/s"},
      {"reference:\n  type: linear\n  p0: [0, 0, 1e200]\n  velocity: [0.05, 0, 0]\n  theta: 0\n", "reference.p0[2]",
       "at most 1000000 m"},
      {"reference:\n  type: lissajous\n  centre: [0, 0]\n  amplitude: [1e300, 1]\n  omega: 0.01\n",
       "reference.amplitude[0]", "at most 1000000 m"},
  };
  for (const Case& c : cases) {
    const ConfigError e = error_of(c.yaml);
    EXPECT_EQ(e.key_path(), c.key) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.what), std::string::npos) << e.what();
  }
  // The bounds themselves are accepted.
  EXPECT_NO_THROW(read("reference:\n  type: sinusoidal\n  x: {rate: 100}\n  z: {offset: 1e6}\n"));
}
