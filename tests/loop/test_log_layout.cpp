// SPDX-License-Identifier: BSD-3-Clause
// Logs by name: the base columns of every simulation log, and rows filled through the indices
// each piece of the loop got for its columns.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "glidetrack/loop/log_layout.h"

using namespace glidetrack;

namespace {
std::string joined(const std::vector<std::string>& c) {
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i) s += (i ? "," : "") + c[i];
  return s;
}
}  // namespace

TEST(LogLayout, BaseHeaderIsTimeStateAchievedThenCommandedInputs) {
  EXPECT_EQ(joined(base_log_columns()), "t,x,y,z,phi,theta,psi,v1,v2,v3,w1,w2,w3,m0,rp1,delta,m0_cmd,rp1_cmd,delta_cmd");
  EXPECT_EQ(joined(tracking_log_columns()),
            joined(base_log_columns()) + ",x_d,y_d,z_d,theta_d,e_rho,e_z,e_theta,xi,e_psi,euler_limit");
}

TEST(LogLayout, RowPutsEachValueUnderItsName) {
  // Given a layout with the base columns after a column of another piece, a state whose
  // elements are 1..12 and distinct inputs
  LogLayout layout;
  const std::size_t other = layout.add("other");
  const BaseColumns base = BaseColumns::add(layout);
  LogRow row(layout);
  Vector12 x;
  for (int i = 0; i < 12; ++i) x[i] = i + 1.0;
  const Input achieved{0.01, 0.02, 0.03}, cmd{-0.01, -0.02, -0.03};
  // When the base piece fills its columns
  base.fill(row.data(), 42.5, x, achieved, cmd);
  // Then each value sits under its column name, and the other piece's column is left unset
  EXPECT_EQ(row[layout.at("t")], 42.5);
  EXPECT_EQ(row[layout.at("x")], 1.0);
  EXPECT_EQ(row[layout.at("psi")], 6.0);
  EXPECT_EQ(row[layout.at("w3")], 12.0);
  EXPECT_EQ(row[layout.at("rp1")], 0.02);
  EXPECT_EQ(row[layout.at("delta_cmd")], -0.03);
  EXPECT_TRUE(std::isnan(row[other]));
}

TEST(LogLayout, SuffixedStateColumnsNameAnEstimate) {
  LogLayout layout;
  const StateColumns truth = StateColumns::add(layout), estimate = StateColumns::add(layout, "_hat");
  EXPECT_EQ(layout.at("theta"), truth.at[kTheta]);
  EXPECT_EQ(layout.at("theta_hat"), estimate.at[kTheta]);
  EXPECT_EQ(layout.size(), 24u);
}

TEST(LogLayout, ANameIsTakenOnce) {
  // Given a layout with the base columns
  LogLayout layout;
  BaseColumns::add(layout);
  // Then a second piece cannot claim one of their names, nor an empty one, and an absent name is refused
  EXPECT_THROW(layout.add("m0"), std::invalid_argument);
  EXPECT_THROW(layout.add(""), std::invalid_argument);
  EXPECT_THROW(layout.at("m0_hat"), std::invalid_argument);
  EXPECT_FALSE(layout.has("m0_hat"));
}

TEST(LogLayout, MeasurementsThatDidNotArriveAreNaN) {
  // Given a cycle in which only the depth arrived
  LogLayout layout;
  const MeasurementColumns m = MeasurementColumns::add(layout);
  LogRow row(layout);
  MeasurementBundle y;
  y.clear();
  y.depth.valid = true;
  y.depth.z = 0.4;
  // When the measurement piece fills its columns
  m.fill(row.data(), y);
  // Then the depth is there, no tag was counted, and the IMU and tag columns are NaN
  EXPECT_EQ(row[layout.at("depth_meas")], 0.4);
  EXPECT_EQ(row[layout.at("tag_count")], 0.0);
  EXPECT_TRUE(std::isnan(row[layout.at("imu_theta")]));
  EXPECT_TRUE(std::isnan(row[layout.at("tag_psi")]));
}
