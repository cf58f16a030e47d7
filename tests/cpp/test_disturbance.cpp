// Disturbance (model/disturbance.cpp): the table disturbance's interpolation and its row cap, and
// the paper's harmonic disturbance against Table 1.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "antisway/model/disturbance.hpp"

namespace antisway {
namespace {

// A table disturbance interpolates linearly between its rows and holds the end rows outside
// (a `+` -> `-` in the interpolation survived: only constant tables were tested).
TEST(Disturbance, TableDisturbanceInterpolatesLinearly) {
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

// The paper's harmonic disturbance is Table 1's, written out here from the paper (a changed
// frequency survived: only the Python logs of Scenario 1 depended on it).
TEST(Disturbance, PaperHarmonicIsTableOne) {
  const Disturbance d = Disturbance::paper_harmonic();
  for (double t : {0.0, 0.0123, 0.5, 1.777, 29.9}) {
    const Vec6 v = d.at(t, 0);
    const double want[6] = {8 * std::sin(105 * M_PI * t + M_PI / 6), 8 * std::sin(85 * M_PI * t + 2 * M_PI / 3),
                            0.4 * std::sin(85 * M_PI * t), 0.4 * std::sin(85 * M_PI * t),
                            0.4 * std::sin(100 * M_PI * t), 0.4 * std::sin(100 * M_PI * t)};
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(v[i], want[i], 1e-12) << t << " " << i;
  }
}

TEST(Disturbance, TableDisturbanceRowsAreCapped) {
  std::vector<double> times(kMaxTableRows + 1), values(6 * (kMaxTableRows + 1), 0.0);
  for (std::size_t k = 0; k < times.size(); ++k) times[k] = static_cast<double>(k);
  const ConfigStatus s = Disturbance::table(times, values).validate();
  EXPECT_EQ(s.field, "times") << s.message;
  times.pop_back();
  values.resize(6 * times.size());
  EXPECT_TRUE(Disturbance::table(times, values).validate().ok());
}

}  // namespace
}  // namespace antisway
