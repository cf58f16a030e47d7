#include "antisway/model/disturbance.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <string>
#include <utility>

#include "antisway/model/noise.hpp"

namespace antisway {
namespace {

ConfigStatus check_vec(const char* field, const Vec6& v, const Range& range) {
  for (int i = 0; i < 6; ++i)
    if (!range.contains(v[i]))
      return ConfigStatus::violation("Disturbance", std::string(field) + "[" + std::to_string(i) + "]", v[i],
                                     range.describe());
  return {};
}

}  // namespace

Disturbance Disturbance::harmonic(const Vec6& amplitude, const Vec6& omega, const Vec6& phase) {
  Disturbance d;
  d.kind = DisturbanceKind::kHarmonic;
  d.amplitude = amplitude;
  d.omega = omega;
  d.phase = phase;
  return d;
}

Disturbance Disturbance::white_noise(const Vec6& stddev, std::uint64_t seed) {
  Disturbance d;
  d.kind = DisturbanceKind::kWhiteNoise;
  d.stddev = stddev;
  d.seed = seed;
  return d;
}

Disturbance Disturbance::table(std::vector<double> times, std::vector<double> values) {
  Disturbance d;
  d.kind = DisturbanceKind::kTable;
  d.times = std::move(times);
  d.values = std::move(values);
  return d;
}

Disturbance Disturbance::paper_harmonic() {
  constexpr double pi = 3.14159265358979323846;
  Vec6 a, w, ph;
  a << 8.0, 8.0, 0.4, 0.4, 0.4, 0.4;
  w << 105.0 * pi, 85.0 * pi, 85.0 * pi, 85.0 * pi, 100.0 * pi, 100.0 * pi;
  ph << pi / 6.0, 2.0 * pi / 3.0, 0.0, 0.0, 0.0, 0.0;
  return harmonic(a, w, ph);
}

template <>
const FieldTable<Disturbance>& fields<Disturbance>() {
  using D = Disturbance;
  static const char* const kForces = "N, N, N m, N m, N m, N m";
  static const FieldTable<D> t{
      "Disturbance",
      "external disturbance D(t) of eq. 2: none, harmonic, white noise or a sampled table",
      {choice_field<&D::kind>("kind", {"none", "harmonic", "white_noise", "table"}, "which constructor built it"),
       real_field<&D::amplitude>("amplitude", kForces, Range::finite(), "harmonic amplitudes"),
       real_field<&D::omega>("omega", "rad/s", Range::finite(), "harmonic angular frequencies"),
       real_field<&D::phase>("phase", "rad", Range::finite(), "harmonic phases"),
       real_field<&D::stddev>("stddev", kForces, Range::non_negative(), "standard deviations of the white noise"),
       integer_field<&D::seed>("seed", "", 0, UINT64_MAX, "seed of the white noise's generator (0 for other kinds)")}};
  return t;
}

const std::vector<DisturbanceKindKeys>& disturbance_kind_keys() {
  static const std::vector<DisturbanceKindKeys> table = {{"none", {}, 0},
                                                         {"paper_harmonic", {}, 0},
                                                         {"harmonic", {"amplitude", "omega", "phase"}, 2},
                                                         {"white_noise", {"stddev", "seed"}, 1},
                                                         {"table", {"times", "values"}, 2}};
  return table;
}

ConfigStatus Disturbance::validate() const {
  switch (kind) {
    case DisturbanceKind::kNone: return {};
    case DisturbanceKind::kHarmonic:
      for (auto c : {check_vec("amplitude", amplitude, Range::finite()), check_vec("omega", omega, Range::finite()),
                     check_vec("phase", phase, Range::finite())})
        if (!c.ok()) return c;
      return {};
    case DisturbanceKind::kWhiteNoise:
      return check_vec("stddev", stddev, Range::non_negative());
    case DisturbanceKind::kTable: {
      if (times.empty()) return ConfigStatus::sentence("Disturbance", "times", "must hold at least one time");
      if (times.size() > static_cast<std::size_t>(kMaxTableRows))
        return ConfigStatus::violation("Disturbance", "times", static_cast<double>(times.size()),
                                       "at most " + std::to_string(kMaxTableRows) + " times (rows)");
      if (values.size() != 6 * times.size())
        return ConfigStatus::sentence("Disturbance", "values",
                                      "must hold 6 values per time (" + std::to_string(6 * times.size()) + "), got " +
                                          std::to_string(values.size()));
      for (std::size_t k = 0; k < times.size(); ++k) {
        const std::string name = "times[" + std::to_string(k) + "]";
        if (!std::isfinite(times[k])) return ConfigStatus::violation("Disturbance", name, times[k], "finite");
        if (k > 0 && !(times[k] > times[k - 1]))
          return ConfigStatus::violation("Disturbance", name, times[k], "> times[" + std::to_string(k - 1) + "] (strictly increasing)");
      }
      for (std::size_t k = 0; k < values.size(); ++k)
        if (!std::isfinite(values[k]))
          return ConfigStatus::violation("Disturbance", "values[" + std::to_string(k) + "]", values[k], "finite");
      return {};
    }
  }
  return ConfigStatus::violation("Disturbance", "kind", static_cast<double>(kind), "in [0, 3]");
}

Vec6 Disturbance::at(double t, std::int64_t interval) const noexcept {
  Vec6 d = Vec6::Zero();
  switch (kind) {
    case DisturbanceKind::kNone: break;
    case DisturbanceKind::kHarmonic: {
      // Coordinates often share a frequency and phase (Table 1 has 4 distinct pairs for 6
      // entries): each distinct sine is evaluated once; the values are bit-identical.
      double sines[6];
      for (int i = 0; i < 6; ++i) {
        int j = 0;
        while (j < i && !(omega[j] == omega[i] && phase[j] == phase[i])) ++j;
        sines[i] = j < i ? sines[j] : std::sin(omega[i] * t + phase[i]);
        d[i] = amplitude[i] * sines[i];
      }
      break;
    }
    case DisturbanceKind::kWhiteNoise: {
      const std::uint64_t base = static_cast<std::uint64_t>(interval) * 6u;
      for (int i = 0; i < 6; ++i) d[i] = stddev[i] * noise::gaussian(seed, base + static_cast<std::uint64_t>(i));
      break;
    }
    case DisturbanceKind::kTable: {
      const std::size_t n = times.size();
      if (n == 0) break;
      if (!(t > times.front())) {
        for (int i = 0; i < 6; ++i) d[i] = values[i];
        break;
      }
      if (t >= times.back()) {
        for (int i = 0; i < 6; ++i) d[i] = values[6 * (n - 1) + i];
        break;
      }
      const std::size_t hi = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
      const std::size_t lo = hi - 1;
      const double w = (t - times[lo]) / (times[hi] - times[lo]);
      for (int i = 0; i < 6; ++i) d[i] = (1.0 - w) * values[6 * lo + i] + w * values[6 * hi + i];
      break;
    }
  }
  return d;
}

}  // namespace antisway

namespace antisway {

DisturbanceEvaluator::DisturbanceEvaluator(const Disturbance& disturbance, double T, int substeps)
    : d_(&disturbance), harmonic_(disturbance.kind == DisturbanceKind::kHarmonic) {
  if (!(T > 0.0) || !std::isfinite(T))
    throw ConfigError(ConfigStatus::violation("DisturbanceEvaluator", "T", T, Range::positive().describe()));
  if (substeps < 1)
    throw ConfigError(ConfigStatus::violation("DisturbanceEvaluator", "substeps", substeps, ">= 1"));
  T_ = T;
  stages_ = 2 * substeps + 1;
  half_h_ = T / (2.0 * substeps);
  inv_half_h_ = (2.0 * substeps) / T;
  if (!harmonic_) return;
  const Disturbance& d = disturbance;
  // Distinct (omega, phase) pairs: libm's sin and cos run once per pair at an anchor.
  for (int i = 0; i < 6; ++i) {
    int g = 0;
    while (g < groups_ && !(omega_[g] == d.omega[i] && phase_[g] == d.phase[i])) ++g;
    if (g == groups_) {
      omega_[g] = d.omega[i];
      phase_[g] = d.phase[i];
      ++groups_;
    }
    group_of_[i] = g;
  }
  for (int c = 0; c < 6; ++c) {
    sin_T_[c] = std::sin(d.omega[c] * T);
    cos_T_[c] = std::cos(d.omega[c] * T);
  }
  stage_.resize(static_cast<std::size_t>(stages_));
  sin_off_.resize(static_cast<std::size_t>(6 * stages_));
  cos_off_.resize(sin_off_.size());
  for (int i = 0; i < stages_; ++i)
    for (int c = 0; c < 6; ++c) {
      // omega i h / 2 from the exact rational offset i T / (2 substeps), one rounding each.
      const double b = d.omega[c] * (static_cast<double>(i) * T / (2.0 * substeps));
      sin_off_[static_cast<std::size_t>(6 * i + c)] = std::sin(b);
      cos_off_[static_cast<std::size_t>(6 * i + c)] = std::cos(b);
    }
}

void DisturbanceEvaluator::begin_period(std::int64_t k) noexcept {
  if (k == k_ + 1 && k % kReanchorPeriods != 0) {
    for (int c = 0; c < 6; ++c) {  // rotation through omega T
      const double s = s0_[c], co = c0_[c];
      s0_[c] = s * cos_T_[c] + co * sin_T_[c];
      c0_[c] = co * cos_T_[c] - s * sin_T_[c];
    }
  } else {
    const double t = static_cast<double>(k) * T_;  // the simulator's t_k, the same expression
    double sg[6], cg[6];
    for (int g = 0; g < groups_; ++g) {
      const double a = omega_[g] * t + phase_[g];  // Disturbance::at's argument at t_k
      sg[g] = std::sin(a);
      cg[g] = std::cos(a);
    }
    for (int c = 0; c < 6; ++c) {
      s0_[c] = sg[group_of_[c]];
      c0_[c] = cg[group_of_[c]];
    }
  }
  k_ = k;
  const double* A = d_->amplitude.data();
  double* v0 = stage_[0].data();
  for (int c = 0; c < 6; ++c) v0[c] = A[c] * s0_[c];
  for (int i = 1; i < stages_; ++i) {
    const double* co = cos_off_.data() + 6 * i;
    const double* so = sin_off_.data() + 6 * i;
    double* v = stage_[static_cast<std::size_t>(i)].data();
    for (int c = 0; c < 6; ++c) v[c] = A[c] * (s0_[c] * co[c] + c0_[c] * so[c]);
  }
}

Vec6 DisturbanceEvaluator::at(double tau, std::int64_t k) noexcept {
  if (!harmonic_) return d_->at(tau, k);
  const double off = tau - static_cast<double>(k) * T_;
  const double r = off * inv_half_h_;
  // A stage time of period k: within 1e-6 of a half step of t_k + i h / 2 (rounding of the
  // stage times is ~1e-16 relative); anything else is evaluated directly.
  if (!(r > -0.5 && r < static_cast<double>(stages_) - 0.5)) return d_->at(tau, k);
  const int i = static_cast<int>(r + 0.5);
  if (!(std::abs(off - static_cast<double>(i) * half_h_) <= 1e-6 * half_h_)) return d_->at(tau, k);
  if (k != k_) begin_period(k);
  return stage_[static_cast<std::size_t>(i)];
}

}  // namespace antisway
