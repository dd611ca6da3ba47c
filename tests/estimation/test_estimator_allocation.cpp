// SPDX-License-Identifier: BSD-3-Clause
// The estimator's hot path allocates nothing. This file replaces the global operator new of the
// test_estimation executable (tests/support/counting_allocator.h) to count heap allocations
// inside a measured window.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "pipeline_fixture.h"
#include "support/counting_allocator.h"

using namespace glidetrack;
using namespace glidetrack::test;

TEST(EstimatorAllocation, CounterSeesAnAllocation) {
  // The counter itself works: a vector that grows allocates.
  AllocationCounter c;
  std::vector<int>* v = new std::vector<int>(100);
  // The pointer escapes: a new-expression whose result nobody sees may be elided (-O1 does).
  asm volatile("" : : "g"(v) : "memory");
  delete v;
  EXPECT_GE(c.count(), 2);
}

TEST(EstimatorAllocation, SensingAndEstimatorUpdatesAllocateNothing) {
  for (const EstimatorParams& params : {default_estimator(), ekf_estimator()}) {
    // Given the sensors, the estimator (the paper's pipeline, then the model EKF) and the plant,
    // all built before the window
    const GliderModel plant(miniglider_params());
    SensorSuite sensors(default_sensors(), paper_tank(), 5);
    const std::unique_ptr<Estimator> made = make_estimator(plant, params);
    Estimator& est = *made;
    const YoYoSpiral spiral;
    State s0;
    s0.x = spiral.initial_state(plant);
    est.reset(s0);
    const Input u = spiral.at(0.0);
    PlantSimulator sim(plant, PlantSettings{});
    sim.reset(s0.x, u);
    int fixes = 0, dead_reckoning = 0;
    long allocations = 0;
    {
      // When 2000 cycles (200 s) of sampling, faults, plant steps and updates run
      AllocationCounter c;
      for (int k = 0; k < 2000; ++k) {
        const double t = 0.1 * k;
        MeasurementBundle y = sensors.sample(t, sim.state());
        if (k % 500 > 400) y.camera.valid = false;  // gaps, to exercise dead reckoning
        if (k % 97 == 0) y.imu.euler[0] = std::nan("");
        const Estimate& e = est.update(y, u, 0.1);
        fixes += e.health.tags_accepted;
        dead_reckoning += e.health.dead_reckoning;
        sim.advance(t, 10);
      }
      allocations = c.count();
    }
    // Then nothing was allocated, and the run did exercise tag updates and dead reckoning
    EXPECT_EQ(allocations, 0);
    EXPECT_GT(fixes, 100);
    EXPECT_GT(dead_reckoning, 50);
  }
}
