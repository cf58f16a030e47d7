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

// The two mode shapers convolved in the order of their impulses (i of a, then j of b), not sorted
// by time: at every rope length impulse k is the same pair, so its time and amplitude are
// continuous in the length even where two impulses pass each other.
ImpulseSequence product(const ImpulseSequence& a, const ImpulseSequence& b) {
  if (a.count * b.count > kMaxImpulses)
    throw ConfigError(ConfigStatus::sentence("InputShaper", "kind",
                                             "convolves at most " + std::to_string(kMaxImpulses) + " impulses"));
  ImpulseSequence s;
  for (int i = 0; i < a.count; ++i)
    for (int j = 0; j < b.count; ++j) {
      s.time[s.count] = a.time[i] + b.time[j];
      s.amplitude[s.count++] = a.amplitude[i] * b.amplitude[j];
    }
  return s;
}

double longest_time(const ImpulseSequence& s) noexcept {
  double t = 0.0;
  for (int i = 0; i < s.count; ++i) t = std::max(t, s.time[i]);
  return t;
}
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
          real_field<&C::rope_range>("rope_range", "m", Range::non_negative(),
                                     "[shortest, longest] hook rope the shaper is designed for (impulses re-timed from the measured length), 0 < shortest < longest; [0, 0]: no range, the single shaper at nominal l1"),
      }};
  return table;
}

ConfigStatus ShaperConfig::validate() const {
  if (auto c = check_fields(*this); !c.ok()) return c;
  return check_rope_range("ShaperConfig", rope_range);
}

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
  if (has_rope_range(config_.rope_range)) {
    rope_nodes_ = rope_grid(config_.rope_range[0], config_.rope_range[1]);
    for (int axis = 0; axis < 2; ++axis) {
      for (double l1 : rope_nodes_) {
        CraneParams p = nominal;
        p.l1 = l1;
        const std::array<SwingMode, 2> modes = swing_modes(p, axis);
        rope_seq_[axis].push_back(product(mode_shaper(config_.kind, modes[0], config_.ei_tolerance),
                                          mode_shaper(config_.kind, modes[1], config_.ei_tolerance)));
        longest = std::max(longest, longest_time(rope_seq_[axis].back()));
      }
    }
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

void InputShaper::reset() noexcept {
  last_ = -1;
  rope_.reset();
}

const ReferenceSample& InputShaper::at(long long n) const noexcept {
  n = std::clamp(n, std::max(0LL, last_ - static_cast<long long>(ring_.size()) + 1), last_);
  return ring_[static_cast<std::size_t>(n % static_cast<long long>(ring_.size()))];
}

void InputShaper::store(const ReferenceSample& r) noexcept {
  ++last_;
  ring_[static_cast<std::size_t>(last_ % static_cast<long long>(ring_.size()))] = r;
}

void InputShaper::advance(const ReferenceSample& raw, double time) noexcept {
  if (last_ < 0) {
    t_first_ = time;
    store(raw);
    return;
  }
  const double steps = std::round((time - t_first_) / period_);
  if (std::isfinite(steps) && steps > static_cast<double>(last_)) {
    // Skipped cycles hold the last sample; more than the buffer holds need not be written.
    const double gap = std::min(steps - static_cast<double>(last_) - 1.0, static_cast<double>(ring_.size()));
    const ReferenceSample held = at(last_);
    for (long long k = 0; k < static_cast<long long>(gap); ++k) store(held);
    store(raw);
  }
}

Eigen::Vector3d InputShaper::delayed(int axis, long long whole, double frac) const noexcept {
  // r(t_n - t_i): between samples n - w - 1 (weight f) and n - w (weight 1 - f).
  const ReferenceSample& a = at(last_ - whole);
  // An impulse a whole number of periods back reads one sample: the one before it has weight 0,
  // and 0 x NaN would let a non-finite sample outside the shaper's support reach the output.
  // For finite samples this is the same sum bit for bit (the accumulators start at +0, so a -0
  // term changes nothing).
  if (frac == 0.0) return Eigen::Vector3d(a.pos[axis], a.vel[axis], a.acc[axis]);
  const ReferenceSample& b = at(last_ - whole - 1);
  return Eigen::Vector3d((1.0 - frac) * a.pos[axis] + frac * b.pos[axis], (1.0 - frac) * a.vel[axis] + frac * b.vel[axis],
                         (1.0 - frac) * a.acc[axis] + frac * b.acc[axis]);
}

namespace {
ReferenceSample zero_sample() noexcept {
  ReferenceSample out;
  out.pos.setZero();
  out.vel.setZero();
  out.acc.setZero();
  return out;
}
}  // namespace

ReferenceSample InputShaper::fixed_sum() const noexcept {
  ReferenceSample out = zero_sample();
  for (int axis = 0; axis < 2; ++axis) {
    const ImpulseSequence& s = seq_[axis];
    for (int i = 0; i < s.count; ++i) {
      const Eigen::Vector3d r = delayed(axis, whole_[axis][i], frac_[axis][i]);
      const double A = s.amplitude[i];
      out.pos[axis] += A * r[0];
      out.vel[axis] += A * r[1];
      out.acc[axis] += A * r[2];
    }
  }
  return out;
}

ImpulseSequence InputShaper::impulses_at(int axis, double l1) const noexcept {
  if (rope_nodes_.empty()) return seq_[axis];
  const RopeGridPoint at = locate_rope_length(rope_nodes_, l1);
  const ImpulseSequence &lo = rope_seq_[axis][static_cast<std::size_t>(at.index)],
                        &hi = rope_seq_[axis][static_cast<std::size_t>(at.index) + 1];
  ImpulseSequence s = lo;
  for (int i = 0; i < s.count; ++i) {
    s.time[i] = (1.0 - at.weight) * lo.time[i] + at.weight * hi.time[i];
    s.amplitude[i] = (1.0 - at.weight) * lo.amplitude[i] + at.weight * hi.amplitude[i];
  }
  return s;
}

// r_s = sum_i A_i(l) r(t - t_i(l)) with l = l(t): its rates carry the impulses' own motion,
// t_i' = (dt_i / dl) l' and A_i' = (dA_i / dl) l'. The slopes are those of the interpolated
// sequence over one grid interval centred on l (h = l (r - 1), r the nodes' ratio): the slope of
// a piecewise linear function averaged over a window is continuous, so the shaped velocity has no
// step where the length passes a node. The terms in l'' are left out.
ReferenceSample InputShaper::scheduled_sum(double l1, double rate) const noexcept {
  ReferenceSample out = zero_sample();
  const double h = l1 * (rope_nodes_[1] / rope_nodes_[0] - 1.0);
  for (int axis = 0; axis < 2; ++axis) {
    const ImpulseSequence s = impulses_at(axis, l1), lo = impulses_at(axis, l1 - 0.5 * h),
                          hi = impulses_at(axis, l1 + 0.5 * h);
    for (int i = 0; i < s.count; ++i) {
      const double td = (hi.time[i] - lo.time[i]) / h * rate, Ad = (hi.amplitude[i] - lo.amplitude[i]) / h * rate;
      const double d = s.time[i] / period_;
      const Eigen::Vector3d r = delayed(axis, static_cast<long long>(std::floor(d)), d - std::floor(d));
      const double A = s.amplitude[i];
      out.pos[axis] += A * r[0];
      out.vel[axis] += A * (1.0 - td) * r[1] + Ad * r[0];
      out.acc[axis] += A * (1.0 - td) * (1.0 - td) * r[2] + 2.0 * Ad * (1.0 - td) * r[1];
    }
  }
  return out;
}

ReferenceSample InputShaper::shape(const ReferenceSample& raw, double time) noexcept {
  advance(raw, time);
  return fixed_sum();
}

ReferenceSample InputShaper::shape(const ReferenceSample& raw, double time, double rope_length,
                                   double rope_rate) noexcept {
  advance(raw, time);
  if (rope_nodes_.empty()) return fixed_sum();
  const bool fresh = std::isfinite(rope_length) && rope_length > 0.0;
  const double l1 = rope_.length(rope_length, 0.0);
  if (!rope_.measured()) return fixed_sum();
  return scheduled_sum(l1, fresh && std::isfinite(rope_rate) ? rope_rate : 0.0);
}

}  // namespace antisway
