// Disturbance (model/disturbance.cpp): the table disturbance's interpolation and its row cap, and
// the paper's harmonic disturbance against Table 1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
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

// The disturbance's field table: its 64-bit seed is an integer field, exact beyond 2^53 where a
// double is not, and checked exactly against its range.
TEST(Disturbance, SeedIsAnExactIntegerField) {
  const Field<Disturbance>* seed = fields<Disturbance>().find("seed");
  ASSERT_NE(seed, nullptr);
  EXPECT_EQ(seed->kind, FieldKind::kInteger);
  EXPECT_FALSE(seed->is_signed);
  EXPECT_EQ(rule_of(*seed), "an integer in [0, 18446744073709551615]");
  Disturbance d = Disturbance::white_noise(Vec6::Ones(), 0);
  const std::uint64_t big = (std::uint64_t{1} << 53) + 1;  // not a double
  seed->set_integer(d, big);
  EXPECT_EQ(d.seed, big);
  EXPECT_EQ(seed->get_integer(d), big);
  EXPECT_NE(static_cast<std::uint64_t>(seed->get(d, 0)), big);  // what the double path would give
  seed->set_integer(d, UINT64_MAX);
  EXPECT_EQ(d.seed, UINT64_MAX);
  EXPECT_TRUE(integer_in_range(*seed, UINT64_MAX));
  EXPECT_TRUE(check_fields(d).ok());
  EXPECT_EQ(integer_text(*seed, UINT64_MAX), "18446744073709551615");
}

struct Box {
  std::int64_t n = 0;
  std::uint32_t u = 1;
};

// An integer field's range is compared exactly, signed or unsigned.
TEST(Disturbance, IntegerFieldRangesAreExact) {
  const Field<Box> n = integer_field<&Box::n>("n", "", -1, 9'007'199'254'740'993ull, "signed, past 2^53");
  const Field<Box> u = integer_field<&Box::u>("u", "", Range::closed(1.0, 4294967295.0), "unsigned 32-bit");
  Box b;
  EXPECT_TRUE(integer_in_range(n, n.get_integer(b)));
  b.n = -1;
  EXPECT_TRUE(integer_in_range(n, n.get_integer(b)));
  b.n = -2;
  EXPECT_FALSE(integer_in_range(n, n.get_integer(b)));
  b.n = 9'007'199'254'740'993;  // the top of the range: a double would round it to 2^53
  EXPECT_TRUE(integer_in_range(n, n.get_integer(b)));
  b.n = 9'007'199'254'740'994;
  EXPECT_FALSE(integer_in_range(n, n.get_integer(b)));
  EXPECT_EQ(integer_text(n, n.get_integer(b)), "9007199254740994");
  b.n = -5;
  EXPECT_EQ(integer_text(n, n.get_integer(b)), "-5");
  EXPECT_EQ(rule_of(u), "an integer in [1, 4294967295]");
  b.u = 0;
  EXPECT_FALSE(integer_in_range(u, u.get_integer(b)));
  u.set_integer(b, 4294967295u);
  EXPECT_EQ(b.u, 4294967295u);
  EXPECT_TRUE(integer_in_range(u, u.get_integer(b)));
}

// The keys of a disturbance table per kind: each a field of the table or one of its columns.
TEST(Disturbance, KindKeysAreFieldsOrColumns) {
  for (const DisturbanceKindKeys& k : disturbance_kind_keys()) {
    EXPECT_LE(k.required, k.keys.size()) << k.kind;
    for (const char* key : k.keys)
      EXPECT_TRUE(fields<Disturbance>().find(key) != nullptr || std::string(key) == "times" ||
                  std::string(key) == "values")
          << k.kind << "." << key;
  }
}

}  // namespace
}  // namespace antisway
