// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "glidetrack/identification/flight_log.h"
#include "glidetrack/identification/synthetic_log.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/model/vehicle_parameters.h"
#include "glidetrack/model/kinematics.h"

using namespace glidetrack;

namespace {

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

Scenario glide_scenario() {
  return load_scenario_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/identification/glide_sawtooth.yaml");
}

std::string error_of(const std::string& path, const LogRequirements& req = {}) {
  try {
    read_flight_log(path, req);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

const char* kHeader = "t,x,y,z,phi,theta,psi,w1,w2,w3,m0,rp1,delta\n";

}  // namespace

TEST(FlightLog, ASimulateLogReadsBackWithAllGroups) {
  // Given a noise-free synthetic log with body velocities, written and read back
  SyntheticLogOptions opt;
  opt.noise = {0.0, 0.0, 0.0};
  opt.body_velocity = true;
  const CsvTable table = synthetic_log(glide_scenario(), opt);
  const std::string path = ::testing::TempDir() + "/full_log.csv";
  write_csv_table(table, path);
  const FlightLog log = read_flight_log(path, {});
  // Then every group is present, the 60 s at 0.1 s give 601 samples and the inputs are the logged ones
  EXPECT_TRUE(log.has_position && log.has_body_velocity && log.has_angular_velocity);
  EXPECT_EQ(log.size(), 601u);
  EXPECT_NEAR(log.sample_period, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(log.u.front().m0, 0.02);
  EXPECT_DOUBLE_EQ(log.u.back().m0, -0.02);  // the buoyancy reversal has finished by 60 s
}

TEST(FlightLog, AGliderWithoutATailLogsTheRollOfItsMassInPlaceOfDelta) {
  // Given a noise-free log of Seawing rolling its movable mass: columns m0, rp1, gamma, no delta
  SyntheticLogOptions opt;
  opt.noise = {0.0, 0.0, 0.0};
  const CsvTable table = synthetic_log(
      load_scenario_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/identification/seawing_spiral_roll_hold.yaml"),
      opt);
  ASSERT_LT(table.column("delta"), 0);
  const std::string path = ::testing::TempDir() + "/seawing_spiral.csv";
  write_csv_table(table, path);
  // When it is read for a vehicle with a rolling mass and no tail
  LogRequirements req;
  req.delta = false;
  req.gamma = true;
  const FlightLog log = read_flight_log(path, req);
  // Then the roll is the logged one, the tail angle 0
  EXPECT_EQ(log.u.front().gamma, 0.0);
  EXPECT_NEAR(log.u.back().gamma, 0.7853981633974483, 1e-9);
  EXPECT_EQ(log.u.back().gamma, table.rows.back()[static_cast<std::size_t>(table.column("gamma"))]);
  for (const Input& u : log.u) EXPECT_EQ(u.delta, 0.0);
  // and read for a vehicle with a tail it is refused for its missing delta, naming the reason
  const std::string e = error_of(path);
  EXPECT_NE(e.find(path + ": missing column 'delta' (the vehicle's tail angle"), std::string::npos) << e;
  // while a tail log read for a rolling mass is refused for its missing gamma
  const std::string tail = temp_file("tail.csv", std::string(kHeader) + "0,0,0,0,0,0,0,0,0,0,0,0,0\n");
  req.delta = true;
  EXPECT_NE(error_of(tail, req).find("missing column 'gamma' (the roll of the vehicle's movable mass"),
            std::string::npos);
}

TEST(FlightLog, MissingColumnNamesFileColumnAndReason) {
  const std::string path = temp_file("no_rp1.csv", "t,x,y,z,phi,theta,psi,w1,w2,w3,m0,delta\n0,0,0,0,0,0,0,0,0,0,0,0\n");
  const std::string e = error_of(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("missing column 'rp1'"), std::string::npos) << e;
}

TEST(FlightLog, RateColumnsAreOptionalWhenTheirWeightIsZero) {
  // Given a log without w1..w3 and without v1..v3
  std::string text = "t,x,y,z,phi,theta,psi,m0,rp1,delta\n";
  for (int k = 0; k < 5; ++k) text += std::to_string(0.1 * k) + ",0,0,0,0,0,0,0,0,0\n";
  const std::string path = temp_file("no_rates.csv", text);
  // Then it is refused when the angular-velocity weight needs them, and read when not
  EXPECT_NE(error_of(path).find("missing column 'w1'"), std::string::npos);
  const FlightLog log = read_flight_log(path, {true, false});
  EXPECT_FALSE(log.has_angular_velocity);
  EXPECT_FALSE(log.has_body_velocity);
}

TEST(FlightLog, NanRowIsNamedByRowAndColumn) {
  std::string text = kHeader;
  text += "0,0,0,0,0,0,0,0,0,0,0,0,0\n0.1,0,0,0,0,nan,0,0,0,0,0,0,0\n0.2,0,0,0,0,0,0,0,0,0,0,0,0\n";
  const std::string e = error_of(temp_file("nan.csv", text));
  EXPECT_NE(e.find("nan.csv:3: column theta: value is not finite"), std::string::npos) << e;
}

TEST(FlightLog, NonMonotonicTimeIsNamedByRow) {
  std::string text = kHeader;
  text += "0,0,0,0,0,0,0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0,0,0,0,0,0,0\n";
  const std::string e = error_of(temp_file("time.csv", text));
  EXPECT_NE(e.find("time.csv:4: column t: time 0.1 s does not increase"), std::string::npos) << e;
}

TEST(FlightLog, NonUniformSamplingIsRefused) {
  std::string text = kHeader;
  for (double t : {0.0, 0.1, 0.2, 0.35, 0.4}) text += std::to_string(t) + ",0,0,0,0,0,0,0,0,0,0,0,0\n";
  const std::string e = error_of(temp_file("jitter.csv", text));
  EXPECT_NE(e.find(":5: column t: step"), std::string::npos) << e;
  EXPECT_NE(e.find("resample"), std::string::npos) << e;
}

TEST(FlightLog, TextInACellIsADataError) {
  std::string text = kHeader;
  text += "0,0,0,0,0,0,0,0,0,0,0,0,0\n0.1,0,0,abc,0,0,0,0,0,0,0,0,0\n";
  const std::string e = error_of(temp_file("text.csv", text));
  EXPECT_NE(e.find("text.csv:3: column z: expected a number, got 'abc'"), std::string::npos) << e;
}

TEST(InitialState, SteadyGlideVelocityIsRecoveredFromPositionsAlone) {
  // Given a noise-free log that starts in a steady glide and has no v1..v3 columns
  SyntheticLogOptions opt;
  opt.noise = {0.0, 0.0, 0.0};
  const Scenario sc = glide_scenario();
  const FlightLog log = flight_log_from_table(synthetic_log(sc, opt), "glide", {});
  ASSERT_FALSE(log.has_body_velocity);
  // When the initial state is estimated with the default 5 s line fit
  const Vector12 x0 = estimate_initial_state(log, {});
  // Then the body velocity is the steady glide's, from R^T times the fitted inertial velocity
  EXPECT_LT((x0.segment<3>(6) - sc.initial.x.segment<3>(6)).norm(), 1e-9);
  EXPECT_NEAR(x0[kTheta], sc.initial.x[kTheta], 1e-12);
  EXPECT_LT(x0.segment<3>(9).norm(), 1e-12);
}

TEST(InitialState, RatesWithoutGyroColumnsComeFromTheEulerAngleSlope) {
  // Given a log with a constant yaw rate of 0.05 rad/s at roll 0.2 rad and pitch -0.3 rad, and no w columns
  std::string text = "t,x,y,z,phi,theta,psi,m0,rp1,delta\n";
  for (int k = 0; k < 30; ++k) {
    const double t = 0.1 * k;
    text += std::to_string(t) + ",0,0,0,0.2,-0.3," + std::to_string(3.1 + 0.05 * t) + ",0,0,0\n";
  }
  const FlightLog log = read_flight_log(temp_file("yaw_rate.csv", text), {true, false});
  const Vector12 x0 = estimate_initial_state(log, {});
  // Then w_B = S_omega^-1 [0, 0, 0.05], and the yaw crossing +pi is unwrapped in the fit
  const Eigen::Vector3d expected = euler_rate_matrix(0.2, -0.3).inverse() * Eigen::Vector3d(0, 0, 0.05);
  EXPECT_LT((x0.segment<3>(9) - expected).norm(), 1e-6);
  EXPECT_NEAR(x0[kPsi], 3.1, 1e-6);
}

TEST(VehicleParameters, EveryNameReachesItsField) {
  // Given Table 1, each identifiable field read by name equals the struct member
  const VehicleParams p = miniglider_params();
  EXPECT_EQ(vehicle_parameter(p, vehicle_parameter_index("m1")), p.m1);
  EXPECT_EQ(vehicle_parameter(p, vehicle_parameter_index("J2")), p.J2);
  EXPECT_EQ(vehicle_parameter(p, vehicle_parameter_index("r_w3")), p.r_w3);
  EXPECT_EQ(vehicle_parameter(p, vehicle_parameter_index("C_MY_delta")), p.hydro.C_MY_delta);
  EXPECT_EQ(vehicle_parameter(p, vehicle_parameter_index("K_q3")), p.hydro.K_q3);
  // and writing through an index changes that field only
  VehicleParams q = p;
  vehicle_parameter(q, vehicle_parameter_index("C_L_alpha")) = 1.0;
  EXPECT_EQ(q.hydro.C_L_alpha, 1.0);
  EXPECT_EQ(q.hydro.C_L0, p.hydro.C_L0);
  // and the paper's vehicle has all 24 fields of Sec. 5.2: m1..m3, J1..J3, m_bar, m_w, r_w3, 15 coefficients
  std::size_t lumped = 0, rigid = 0;
  for (const VehicleParameterInfo& i : identifiable_parameters()) {
    lumped += describes(i, MassModel::kLumped) ? 1 : 0;
    rigid += describes(i, MassModel::kRigidBody) ? 1 : 0;
  }
  EXPECT_EQ(lumped, 24u);
  // and a rigid body its 15 coefficients, 8 added masses, the hull's 3 inertias and its centre-of-mass height
  EXPECT_EQ(rigid, 27u);
  EXPECT_EQ(vehicle_parameter(p, vehicle_parameter_index("hull_com_z")), p.rigid.hull_com[2]);
  EXPECT_THROW(vehicle_parameter_index("C_X"), std::invalid_argument);
}

TEST(VehicleParameters, TailTermsActOnlyOnAVehicleWithATailAndAddedMassesStayNonNegative) {
  // Given the Miniglider (lumped, a tail) and Seawing (a rigid body that rolls its mass instead)
  const VehicleParams mini = miniglider_params();
  const VehicleParams seawing = load_vehicle_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/vehicles/seawing.yaml");
  const auto info = [](const char* name) {
    return identifiable_parameters()[static_cast<std::size_t>(vehicle_parameter_index(name))];
  };
  // Then the tail terms act on the Miniglider only, the sideslip and damping terms on both
  for (const char* tail : {"C_D_delta", "C_Fs_delta", "C_MY_delta"}) {
    EXPECT_TRUE(acts_on(info(tail), mini)) << tail;
    EXPECT_FALSE(acts_on(info(tail), seawing)) << tail;
  }
  for (const char* both : {"C_MY_beta", "K_q3"}) EXPECT_TRUE(acts_on(info(both), seawing)) << both;
  // and each mass field acts on its own mass model only
  EXPECT_FALSE(acts_on(info("m1"), seawing));
  EXPECT_FALSE(acts_on(info("Z_wdot"), mini));
  EXPECT_TRUE(acts_on(info("Z_wdot"), seawing));
  // and the sign each field must keep is the one validate(VehicleParams) asks for
  for (const char* nn : {"m_w", "X_udot", "Z_wdot", "M_qdot"}) {
    EXPECT_TRUE(info(nn).must_be_non_negative) << nn;
    EXPECT_FALSE(info(nn).must_be_positive) << nn;
  }
  for (const char* any : {"r_w3", "Z_qdot", "hull_com_z", "C_M0"}) {
    EXPECT_FALSE(info(any).must_be_non_negative) << any;
    EXPECT_FALSE(info(any).must_be_positive) << any;
  }
  EXPECT_TRUE(info("hull_J2").must_be_positive);
  VehicleParams negative = seawing;
  negative.rigid.added_mass.Z_wdot = -1.0;
  EXPECT_THROW(validate(negative), std::invalid_argument);
}

TEST(FlightLog, AFiniteValueTooLargeToSquareIsNamedByRowAndColumn) {
  // x = 1e300 squared to an infinite cost for every vehicle; identify then ranked nothing.
  std::string text = kHeader;
  text += "0,0,0,0,0,0,0,0,0,0,0,0,0\n0.1,1e300,0,0,0,0,0,0,0,0,0,0,0\n0.2,0,0,0,0,0,0,0,0,0,0,0,0\n";
  const std::string e = error_of(temp_file("huge.csv", text));
  EXPECT_NE(e.find("huge.csv:3: column x: expected a value of magnitude at most 1000000"), std::string::npos) << e;
}
