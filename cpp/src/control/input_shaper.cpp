#include "antisway/control/input_shaper.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "antisway/control/tde_lqr.hpp"

namespace antisway {

namespace {
constexpr double kPi = 3.14159265358979323846;
// The ring buffer's cap: a shaper longer than this many control periods is a configuration
// error (at T = 2 ms, 2000 s of delay), not a memory exhaustion.
constexpr double kMaxShaperSamples = 1.0e6;
}  // namespace

const char* to_string(ShaperKind k) noexcept {
  switch (k) {
    case ShaperKind::kZv: return "zv";
    case ShaperKind::kZvd: return "zvd";
    case ShaperKind::kEi: return "ei";
    case ShaperKind::kNone: return "none";
  }
  return "zvd";
}

template <>
const FieldTable<ShaperConfig>& fields<ShaperConfig>() {
  using C = ShaperConfig;
  static const FieldTable<ShaperConfig> table{
      "ShaperConfig",
      "Input shaper on the reference: ZV, ZVD or EI per swing mode, the two modes convolved.",
      {
          choice_field<&C::kind>("kind", {"zv", "zvd", "ei", "none"},
                                 "the shaper of each swing mode (zero vibration, and derivative, extra insensitive, "
                                 "or none)"),
          real_field<&C::ei_tolerance>("ei_tolerance", "", Range::open_closed(0.0, 0.5),
                                       "residual vibration the EI shaper accepts at the nominal frequency (fraction)"),
      }};
  return table;
}

ConfigStatus ShaperConfig::validate() const { return check_fields(*this); }

std::array<SwingMode, 2> swing_modes(const CraneParams& p, int axis) {
  throw_if(p.validate());
  CraneParams q = p;
  if (axis == 1) {  // the y-plane's own air damping, as TdeLqr uses it
    q.d_1 = p.d_2;
    q.d_3 = p.d_4;
  }
  Mat6x6 A;
  Vec6 B;
  pendulum_axis_model(q, A, B);
  const Eigen::Matrix4d S = A.block<4, 4>(2, 2);  // [th_hook, th_payload, their rates]
  const Eigen::EigenSolver<Eigen::Matrix4d> es(S, false);
  std::array<SwingMode, 2> out{};
  int n = 0;
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> l = es.eigenvalues()[i];
    if (l.imag() <= 0.0) continue;  // one of each conjugate pair
    if (n == 2) break;
    out[n].omega = std::abs(l);
    out[n].zeta = -l.real() / std::abs(l);
    ++n;
  }
  if (n != 2 || !(out[0].zeta < 1.0) || !(out[1].zeta < 1.0))
    throw ConfigError(ConfigStatus::sentence("CraneParams", "l1, l2, d_1 .. d_4",
                                             "give no two under-damped swing modes to shape"));
  if (out[0].omega > out[1].omega) std::swap(out[0], out[1]);
  return out;
}

ImpulseSequence mode_shaper(ShaperKind kind, const SwingMode& mode, double V) {
  const double wd = mode.omega * std::sqrt(1.0 - mode.zeta * mode.zeta);
  const double half = kPi / wd;  // half a damped period
  const double K = std::exp(-mode.zeta * kPi / std::sqrt(1.0 - mode.zeta * mode.zeta));
  ImpulseSequence s;
  switch (kind) {
    case ShaperKind::kZv:
      s.count = 2;
      s.amplitude = {1.0, K};
      break;
    case ShaperKind::kZvd:
      s.count = 3;
      s.amplitude = {1.0, 2.0 * K, K * K};
      break;
    case ShaperKind::kNone:
      s.count = 1;
      s.amplitude = {1.0};
      break;
    case ShaperKind::kEi: {
      // The EI shaper [a, 1 - 2a, a] of the undamped mode, each impulse weighted by K^i as for
      // ZV and ZVD; a is chosen so that the residual at the nominal frequency is exactly V:
      // K^2 (4a - 1) / (a (1 + K^2) + (1 - 2a) K) = V (a = (1 + V) / 4 when undamped).
      const double a = (K * K + V * K) / (4.0 * K * K - V * (1.0 - K) * (1.0 - K));
      s.count = 3;
      s.amplitude = {a, (1.0 - 2.0 * a) * K, a * K * K};
      break;
    }
  }
  double sum = 0.0;
  for (int i = 0; i < s.count; ++i) {
    s.time[i] = i * half;
    sum += s.amplitude[i];
  }
  for (int i = 0; i < s.count; ++i) s.amplitude[i] /= sum;
  // A mode damped too heavily has no shaper of this kind with positive impulses: the EI weight
  // a turns negative once K < sqrt(V / (2 - V)) (zeta above 0.504 at V = 0.05, where the sum
  // of the weights is negative and they grow without bound), and every kind's later impulses
  // vanish when K underflows (zeta within about 1e-5 of 1), which for EI is 0 / 0.
  for (int i = 0; i < s.count; ++i)
    if (!(s.amplitude[i] > 0.0) || !std::isfinite(s.amplitude[i]))
      throw ConfigError(ConfigStatus::sentence(
          "ShaperConfig", "kind",
          std::string("'") + to_string(kind) + "' has no shaper of positive impulses for a swing mode this damped (zeta = " +
              format_value(mode.zeta) + ", omega = " + format_value(mode.omega) + " rad/s)" +
              (kind == ShaperKind::kEi ? ": EI needs exp(-zeta pi / sqrt(1 - zeta^2)) > sqrt(V / (2 - V)), V = ei_tolerance"
                                       : "")));
  return s;
}

ImpulseSequence convolve(const ImpulseSequence& a, const ImpulseSequence& b) {
  if (a.count * b.count > kMaxImpulses)
    throw ConfigError(ConfigStatus::sentence("InputShaper", "kind",
                                             "convolves at most " + std::to_string(kMaxImpulses) + " impulses"));
  ImpulseSequence s;
  std::array<std::pair<double, double>, kMaxImpulses> tmp{};
  for (int i = 0; i < a.count; ++i)
    for (int j = 0; j < b.count; ++j) tmp[s.count++] = {a.time[i] + b.time[j], a.amplitude[i] * b.amplitude[j]};
  std::sort(tmp.begin(), tmp.begin() + s.count);
  for (int i = 0; i < s.count; ++i) {
    s.time[i] = tmp[i].first;
    s.amplitude[i] = tmp[i].second;
  }
  return s;
}

double residual_vibration(const ImpulseSequence& s, const SwingMode& mode) noexcept {
  const double sigma = mode.zeta * mode.omega;
  const double wd = mode.omega * std::sqrt(1.0 - mode.zeta * mode.zeta);
  double c = 0.0, sn = 0.0;
  const double tn = s.duration();
  for (int i = 0; i < s.count; ++i) {
    const double w = s.amplitude[i] * std::exp(sigma * (s.time[i] - tn));
    c += w * std::cos(wd * s.time[i]);
    sn += w * std::sin(wd * s.time[i]);
  }
  return std::hypot(c, sn);
}

InputShaper::InputShaper(const ShaperConfig& config, const CraneParams& nominal, double period)
    : config_(config), period_(period) {
  throw_if(config_.validate());
  if (!(std::isfinite(period) && period > 0.0))
    throw ConfigError(ConfigStatus::violation("InputShaper", "period", period, "> 0 and finite"));
  double longest = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    modes_[axis] = swing_modes(nominal, axis);
    seq_[axis] = convolve(mode_shaper(config_.kind, modes_[axis][0], config_.ei_tolerance),
                          mode_shaper(config_.kind, modes_[axis][1], config_.ei_tolerance));
    for (int i = 0; i < seq_[axis].count; ++i) {
      const double d = seq_[axis].time[i] / period_;
      whole_[axis][i] = static_cast<long long>(std::floor(d));
      frac_[axis][i] = d - std::floor(d);
    }
    longest = std::max(longest, seq_[axis].duration());
  }
  const double samples = std::ceil(longest / period_) + 2.0;
  if (!(samples <= kMaxShaperSamples))
    throw ConfigError(ConfigStatus::sentence(
        "InputShaper", "period",
        "gives a shaper of " + format_value(samples) + " periods (at most " + format_value(kMaxShaperSamples) +
            "): the period is too short for "
        "swing modes this slow"));
  ring_.resize(static_cast<std::size_t>(samples));
}

double InputShaper::delay() const noexcept { return std::max(seq_[0].duration(), seq_[1].duration()); }

void InputShaper::reset() noexcept { last_ = -1; }

const ReferenceSample& InputShaper::at(long long n) const noexcept {
  n = std::clamp(n, std::max(0LL, last_ - static_cast<long long>(ring_.size()) + 1), last_);
  return ring_[static_cast<std::size_t>(n % static_cast<long long>(ring_.size()))];
}

void InputShaper::store(const ReferenceSample& r) noexcept {
  ++last_;
  ring_[static_cast<std::size_t>(last_ % static_cast<long long>(ring_.size()))] = r;
}

ReferenceSample InputShaper::shape(const ReferenceSample& raw, double time) noexcept {
  if (last_ < 0) {
    t_first_ = time;
    store(raw);
  } else {
    const double steps = std::round((time - t_first_) / period_);
    if (std::isfinite(steps) && steps > static_cast<double>(last_)) {
      // Skipped cycles hold the last sample; more than the buffer holds need not be written.
      const double gap = std::min(steps - static_cast<double>(last_) - 1.0, static_cast<double>(ring_.size()));
      const ReferenceSample held = at(last_);
      for (long long k = 0; k < static_cast<long long>(gap); ++k) store(held);
      store(raw);
    }
  }
  ReferenceSample out;
  out.pos.setZero();
  out.vel.setZero();
  out.acc.setZero();
  for (int axis = 0; axis < 2; ++axis) {
    const ImpulseSequence& s = seq_[axis];
    for (int i = 0; i < s.count; ++i) {
      // r(t_n - t_i): between samples n - w - 1 (weight f) and n - w (weight 1 - f).
      const long long w = whole_[axis][i];
      const double f = frac_[axis][i];
      const ReferenceSample& a = at(last_ - w);
      const double A = s.amplitude[i];
      if (f == 0.0) {
        // An impulse a whole number of periods back reads one sample: the one before it has
        // weight 0, and 0 x NaN would let a non-finite sample outside the shaper's support
        // reach the output. For finite samples this is the same sum bit for bit (the
        // accumulators start at +0, so a -0 term changes nothing).
        out.pos[axis] += A * a.pos[axis];
        out.vel[axis] += A * a.vel[axis];
        out.acc[axis] += A * a.acc[axis];
        continue;
      }
      const ReferenceSample& b = at(last_ - w - 1);
      out.pos[axis] += A * ((1.0 - f) * a.pos[axis] + f * b.pos[axis]);
      out.vel[axis] += A * ((1.0 - f) * a.vel[axis] + f * b.vel[axis]);
      out.acc[axis] += A * ((1.0 - f) * a.acc[axis] + f * b.acc[axis]);
    }
  }
  return out;
}

}  // namespace antisway
