// Gaps the C++ mutation run (tests/mutation/cpp_mutants.py, docs/reliability.md) found: each test
// kills a mutant that survived the rest of the suite.
#include <gtest/gtest.h>

#include <vector>

#include "antisway/control/controller.hpp"
#include "antisway/model/disturbance.hpp"

namespace antisway {
namespace {

// FaultPolicy::check: every coordinate alone beyond its bound is out of range (a check that
// needed both axes at once, `||` -> `&&`, survived: the tests moved x and y together).
TEST(MutationGaps, EachCoordinateAloneIsCheckedAgainstItsBound) {
  const FaultPolicy p;
  EXPECT_EQ(p.check(Measurement{}), MeasurementFault::kNone);
  for (int i = 0; i < 6; ++i) {
    Measurement q, qd;
    q.q[i] = 1.01 * (i < 2 ? p.max_abs_position : p.max_abs_angle);
    qd.qd[i] = 1.01 * (i < 2 ? p.max_abs_velocity : p.max_abs_rate);
    EXPECT_EQ(p.check(q), MeasurementFault::kOutOfRange) << "q[" << i << "]";
    EXPECT_EQ(p.check(qd), MeasurementFault::kOutOfRange) << "qd[" << i << "]";
    q.q[i] *= 0.98;
    qd.qd[i] *= 0.98;
    EXPECT_EQ(p.check(q), MeasurementFault::kNone) << "q[" << i << "] inside";
    EXPECT_EQ(p.check(qd), MeasurementFault::kNone) << "qd[" << i << "] inside";
  }
}

// A table disturbance interpolates linearly between its rows and holds the end rows outside
// (a `+` -> `-` in the interpolation survived: only constant tables were tested).
TEST(MutationGaps, TableDisturbanceInterpolatesLinearly) {
  std::vector<double> values(18);
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 6; ++i) values[6 * r + i] = (r + 1) * 10.0 + i * (r == 1 ? -1.0 : 1.0);
  const Disturbance d = Disturbance::table({0.0, 1.0, 3.0}, values);
  ASSERT_TRUE(d.validate().ok());
  for (int i = 0; i < 6; ++i) {
    const double v0 = values[i], v1 = values[6 + i], v2 = values[12 + i];
    EXPECT_EQ(d.at(-1.0, 0)[i], v0);
    EXPECT_DOUBLE_EQ(d.at(0.25, 0)[i], 0.75 * v0 + 0.25 * v1);
    EXPECT_DOUBLE_EQ(d.at(2.0, 0)[i], 0.5 * v1 + 0.5 * v2);
    EXPECT_EQ(d.at(5.0, 0)[i], v2);
  }
}

}  // namespace
}  // namespace antisway
