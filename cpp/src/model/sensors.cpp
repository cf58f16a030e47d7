#include "antisway/model/sensors.hpp"

#include <cmath>
#include <limits>

#include "antisway/model/noise.hpp"

namespace antisway {
namespace {

constexpr const char* kChannel[6] = {"x", "y", "th1", "th2", "th3", "th4"};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Stream keys: one Gaussian and one uniform stream per channel and seed.
std::uint64_t stream(std::int64_t seed, int channel, std::uint64_t kind) noexcept {
  return noise::mix64(static_cast<std::uint64_t>(seed) * 16u + static_cast<std::uint64_t>(channel) * 2u + kind);
}

// Uniform in [0, 1) from the top 53 bits.
double uniform(std::uint64_t key, std::uint64_t index) noexcept {
  return static_cast<double>(noise::mix64(key ^ noise::mix64(index)) >> 11) * (1.0 / 9007199254740992.0);
}

// Table 1's moving masses per axis (x: M1 + m1 + m2, y: M2 + m1 + m2) [kg].
Vec2 lab_moving_mass() noexcept {
  const CraneParams lab;
  return Vec2(lab.M1 + lab.m1 + lab.m2, lab.M2 + lab.m1 + lab.m2);
}

}  // namespace

template <>
const FieldTable<SensorConfig>& fields<SensorConfig>() {
  using C = SensorConfig;
  static const FieldTable<SensorConfig> table{
      "SensorConfig",
      "The measurement chain per channel [x, y, th1, th2, th3, th4]: what the controller's host reads of the plant.",
      {
          real_field<&C::measured>("measured", "", Range::closed(0.0, 1.0), "1 if the channel is measured, 0 if not"),
          real_field<&C::resolution>("resolution", "m, rad", Range::closed(0.0, 1.0),
                                     "quantisation step (0: none)"),
          real_field<&C::noise_std>("noise_std", "m, rad", Range::closed(0.0, 1.0),
                                    "standard deviation of the Gaussian noise of each sample"),
          real_field<&C::bias>("bias", "m, rad", Range::closed(-1.0, 1.0), "constant offset of the reading"),
          real_field<&C::latency>("latency", "s", Range::closed(0.0, kMaxSensorDelay),
                                  "delay of the reading, whole control periods"),
          real_field<&C::period>("period", "s", Range::closed(0.0, kMaxSensorDelay),
                                 "sample period, a whole number of control periods (0: every control period)"),
          real_field<&C::dropout_fraction>("dropout_fraction", "", Range::closed(0.0, 0.5),
                                           "expected fraction of the channel's samples that read NaN"),
          integer_field<&C::dropout_length>("dropout_length", "", Range::closed(1.0, 1000.0),
                                            "sensor samples per dropout burst"),
          integer_field<&C::seed>("seed", "", Range::closed(0.0, 4294967295.0),
                                  "seed of the noise and dropout streams"),
          real_field<&C::force_measured>("force_measured", "", Range::closed(0.0, 1.0),
                                         "1 if the drive of the axis [x, y] reports the force it applied, 0 if not"),
          real_field<&C::force_resolution>("force_resolution", "N", Range::closed(0.0, 1e7),
                                           "quantisation step of the applied-force report (0: none)"),
          real_field<&C::force_noise_std>("force_noise_std", "N", Range::closed(0.0, 1e7),
                                          "standard deviation of the Gaussian noise of the applied-force report"),
          real_field<&C::force_latency>("force_latency", "s", Range::closed(0.0, kMaxSensorDelay),
                                        "delay of the applied-force report, whole control periods"),
          real_field<&C::rope_resolution>("rope_resolution", "m", Range::closed(0.0, 1.0),
                                          "quantisation step of the hoist encoder's rope length (0: none)"),
          real_field<&C::rope_latency>("rope_latency", "s", Range::closed(0.0, kMaxSensorDelay),
                                       "delay of the hoist encoder's reading, whole control periods"),
          real_field<&C::rope_dropout_fraction>("rope_dropout_fraction", "", Range::closed(0.0, 0.5),
                                                "expected fraction of the hoist encoder's samples that read NaN"),
      }};
  return table;
}

ConfigStatus SensorConfig::validate() const {
  if (auto c = check_fields(*this); !c.ok()) return c;
  for (int i = 0; i < 6; ++i)
    if (measured[i] != 0.0 && measured[i] != 1.0)
      return ConfigStatus::violation("SensorConfig", std::string("measured[") + kChannel[i] + "]", measured[i],
                                     "0 (not measured) or 1 (measured)");
  for (int i = 0; i < 2; ++i)
    if (force_measured[i] != 0.0 && force_measured[i] != 1.0)
      return ConfigStatus::violation("SensorConfig", std::string("force_measured[") + kChannel[i] + "]",
                                     force_measured[i], "0 (not reported) or 1 (reported)");
  return {};
}

int whole_periods(double duration, double T) noexcept {
  if (!(T > 0.0) || !std::isfinite(duration)) return -1;
  const double n = duration / T, r = std::nearbyint(n);
  return std::abs(n - r) <= 1e-9 * std::max(1.0, r) ? static_cast<int>(r) : -1;
}

ConfigStatus SensorConfig::check_period(double T) const {
  if (auto c = validate(); !c.ok()) return c;
  for (int i = 0; i < 6; ++i) {
    const std::string at = std::string("[") + kChannel[i] + "]";
    if (whole_periods(latency[i], T) < 0)
      return ConfigStatus::violation("SensorConfig", "latency" + at, latency[i],
                                     "a whole number of control periods (T = " + format_value(T) + " s)");
    if (period[i] != 0.0 && whole_periods(period[i], T) < 1)
      return ConfigStatus::violation("SensorConfig", "period" + at, period[i],
                                     "0 or a whole number of control periods (T = " + format_value(T) + " s)");
  }
  for (int i = 0; i < 2; ++i)
    if (whole_periods(force_latency[i], T) < 0)
      return ConfigStatus::violation("SensorConfig", std::string("force_latency[") + kChannel[i] + "]",
                                     force_latency[i],
                                     "a whole number of control periods (T = " + format_value(T) + " s)");
  if (whole_periods(rope_latency, T) < 0)
    return ConfigStatus::violation("SensorConfig", "rope_latency", rope_latency,
                                   "a whole number of control periods (T = " + format_value(T) + " s)");
  return {};
}

bool SensorConfig::ideal() const noexcept {
  const SensorConfig d;
  return measured == d.measured && resolution == d.resolution && noise_std == d.noise_std && bias == d.bias &&
         latency == d.latency && period == d.period && dropout_fraction == d.dropout_fraction &&
         force_resolution == d.force_resolution &&
         force_noise_std == d.force_noise_std && force_latency == d.force_latency &&
         rope_resolution == d.rope_resolution && rope_latency == d.rope_latency &&
         rope_dropout_fraction == d.rope_dropout_fraction;
}

const std::vector<std::string>& sensor_preset_names() {
  static const std::vector<std::string> names{"ideal", "lab", "industrial"};
  return names;
}

SensorConfig sensor_preset(const std::string& name) {
  SensorConfig s;
  if (name == "ideal") return s;
  const Vec6 trolley = (Vec6() << 1, 1, 0, 0, 0, 0).finished(), angles = Vec6::Ones() - trolley;
  // Force reports in fractions of a drive rating of 1 m/s^2 times Table 1's moving mass per axis
  // (docs/sensing.md): 25 N (x), 45 N (y).
  const Vec2 rating = lab_moving_mass() * 1.0;  // [N] = [kg] x 1 m/s^2
  if (name == "lab") {  // a laboratory rig: fine encoders, a good angle sensor read at the loop rate
    s.resolution = 1e-5 * trolley;
    s.noise_std = 0.5e-3 * angles;
    s.force_noise_std = 0.002 * rating;  // the servo amplifier's current measurement
    s.rope_resolution = 1e-5;            // the hoist motor's encoder, as fine as the trolleys'
    return s;
  }
  if (name == "industrial") {  // a production crane: coarse encoders, a camera or IMU on the hook
    s.resolution = 1e-4 * trolley + 1e-3 * angles;
    s.noise_std = 2e-3 * angles;
    s.period = 0.01 * angles;
    s.latency = 0.02 * angles;
    s.dropout_fraction = 0.01 * angles;
    s.force_resolution = 0.001 * rating;  // a VFD's actual-torque word: 0.1 % of rating
    s.force_noise_std = 0.01 * rating;    // its torque estimate: 1 % of rating
    s.rope_resolution = 1e-4;             // the drum encoder over the rope's layers: 0.1 mm, as the trolleys'
    s.rope_latency = 0.01;                // read over the fieldbus from the hoist drive
    s.rope_dropout_fraction = 0.001;      // a lost fieldbus telegram now and then
    return s;
  }
  std::string all;
  for (const auto& n : sensor_preset_names()) all += (all.empty() ? "'" : ", '") + n + "'";
  throw ConfigError(ConfigStatus::sentence("SensorConfig", "preset", "must be one of " + all + " (got '" + name + "')"));
}

SensorConfig crane_sensor_preset(const std::string& name, const CraneParams& crane) {
  throw_if(crane.validate());
  SensorConfig s = sensor_preset(name);
  const double mass[2] = {crane.M1 + crane.m1 + crane.m2, crane.M2 + crane.m1 + crane.m2};
  const Vec2 lab_mass = lab_moving_mass();
  for (int i = 0; i < 2; ++i) {
    s.force_resolution[i] *= mass[i] / lab_mass[i];
    s.force_noise_std[i] *= mass[i] / lab_mass[i];
  }
  return s;
}

SensorChain::SensorChain(const SensorConfig& config, double T) : config_(config) {
  throw_if(config_.check_period(T));
  for (int i = 0; i < 6; ++i) {
    latency_[i] = whole_periods(config_.latency[i], T);
    period_[i] = config_.period[i] == 0.0 ? 1 : whole_periods(config_.period[i], T);
    // A burst of L samples starts at a good sample with probability p: the long-run dropped
    // fraction is p L / (p L + 1 - p), solved for p.
    const double f = config_.dropout_fraction[i], L = config_.dropout_length;
    burst_start_[i] = f / (L * (1.0 - f) + f);
    line_[i].assign(static_cast<std::size_t>(latency_[i]) + 1, kNaN);
  }
  for (int i = 0; i < 2; ++i) {
    force_latency_[i] = whole_periods(config_.force_latency[i], T);
    force_line_[i].assign(static_cast<std::size_t>(force_latency_[i]) + 1, kNaN);
  }
  rope_latency_ = whole_periods(config_.rope_latency, T);
  const double f = config_.rope_dropout_fraction, L = config_.dropout_length;
  rope_burst_start_ = f / (L * (1.0 - f) + f);
  rope_line_.assign(static_cast<std::size_t>(rope_latency_) + 1, kNaN);
  reset(Vec6::Zero());
}

double SensorChain::read(int i, std::int64_t n, double q) noexcept {
  const std::uint64_t index = static_cast<std::uint64_t>(n);  // n < 0 (before t = 0) wraps: its own draws
  if (burst_left_[i] > 0) {
    --burst_left_[i];
    ++dropped_[i];
    return kNaN;
  }
  if (burst_start_[i] > 0.0 && uniform(stream(config_.seed, i, 1), index) < burst_start_[i]) {
    burst_left_[i] = config_.dropout_length - 1;
    ++dropped_[i];
    return kNaN;
  }
  double v = q + config_.bias[i];
  if (config_.noise_std[i] > 0.0) v += config_.noise_std[i] * noise::gaussian(stream(config_.seed, i, 0), index);
  const double step = config_.resolution[i];
  return step > 0.0 ? step * std::nearbyint(v / step) : v;
}

// Streams 6 and 7 (the force of x and y) follow the six coordinate channels' streams.
double SensorChain::read_force(int axis, std::int64_t k, double f) const noexcept {
  if (!config_.force_is_measured(axis)) return kNaN;
  const int channel = 6 + axis;
  double v = f;
  if (config_.force_noise_std[axis] > 0.0)
    v += config_.force_noise_std[axis] * noise::gaussian(stream(config_.seed, channel, 0), static_cast<std::uint64_t>(k));
  const double step = config_.force_resolution[axis];
  return step > 0.0 ? step * std::nearbyint(v / step) : v;
}

void SensorChain::sample_force(std::int64_t k, const Vec2& applied, SensorReading& out) noexcept {
  for (int i = 0; i < 2; ++i) {
    std::vector<double>& line = force_line_[i];
    const std::int64_t size = static_cast<std::int64_t>(line.size());
    line[static_cast<std::size_t>((k + force_latency_[i]) % size)] = read_force(i, k, applied[i]);
    out.force[i] = line[static_cast<std::size_t>(k % size)];
  }
}

// Stream 8 (after the two force channels): the hoist encoder's dropouts.
double SensorChain::read_rope(std::int64_t k, double l) noexcept {
  if (rope_burst_left_ > 0) {
    --rope_burst_left_;
    ++rope_dropped_;
    return kNaN;
  }
  if (rope_burst_start_ > 0.0 && uniform(stream(config_.seed, 8, 1), static_cast<std::uint64_t>(k)) < rope_burst_start_) {
    rope_burst_left_ = config_.dropout_length - 1;
    ++rope_dropped_;
    return kNaN;
  }
  const double step = config_.rope_resolution;
  return step > 0.0 ? step * std::nearbyint(l / step) : l;
}

// Before t = 0 the rope stood at rope_length: its readings fill the delay line.
void SensorChain::reset_rope(double rope_length) noexcept {
  rope_burst_left_ = 0;
  for (int j = 0; j < rope_latency_; ++j) rope_line_[static_cast<std::size_t>(j)] = read_rope(j - rope_latency_, rope_length);
  rope_burst_left_ = 0;
  rope_dropped_ = 0;
}

void SensorChain::sample_rope(std::int64_t k, double rope_length, SensorReading& out) noexcept {
  const std::int64_t size = static_cast<std::int64_t>(rope_line_.size());
  rope_line_[static_cast<std::size_t>((k + rope_latency_) % size)] = read_rope(k, rope_length);
  out.rope_length = rope_line_[static_cast<std::size_t>(k % size)];
}

void SensorChain::reset(const Vec6& q0) noexcept {
  // Before t = 0 the drives were idle: their reports of zero force fill the delay lines.
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < force_latency_[i]; ++j) force_line_[i][static_cast<std::size_t>(j)] = read_force(i, j - force_latency_[i], 0.0);
  for (int i = 0; i < 6; ++i) {
    burst_left_[i] = 0;
    dropped_[i] = 0;
    std::vector<double>& line = line_[i];
    const int L = latency_[i], P = period_[i];
    // Slot j holds the reading of control sample j - L (j = 0 .. L - 1 before t = 0): taken at
    // the last sensor sample at or before it, of the crane at rest at q0.
    for (int j = 0; j < L; ++j) {
      const std::int64_t k = j - L;
      const std::int64_t n = (k - (((k % P) + P) % P)) / P;  // floor(k / P)
      if (j == 0 || (((k % P) + P) % P) == 0)
        line[j] = config_.is_measured(i) ? read(i, n, q0[i]) : kNaN;
      else
        line[j] = line[j - 1];
    }
    held_[i] = L > 0 ? line[L - 1] : kNaN;
    dropped_[i] = 0;  // draws before t = 0 are not the run's dropouts
  }
}

void SensorChain::sample(std::int64_t k, const Vec6& q_true, SensorReading& out) noexcept {
  out.fresh = 0;
  for (int i = 0; i < 6; ++i) {
    const int L = latency_[i], P = period_[i];
    const std::size_t size = static_cast<std::size_t>(L) + 1;
    if (k % P == 0) held_[i] = config_.is_measured(i) ? read(i, k / P, q_true[i]) : kNaN;
    line_[i][static_cast<std::size_t>((k + L) % static_cast<std::int64_t>(size))] = held_[i];
    out.value[i] = line_[i][static_cast<std::size_t>(k % static_cast<std::int64_t>(size))];
    if (config_.is_measured(i) && ((k - L) % P + P) % P == 0) out.fresh |= static_cast<std::uint8_t>(1u << i);
  }
}

}  // namespace antisway
