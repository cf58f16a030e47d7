#include "antisway/control/hoist_loop.hpp"

#include <cmath>

namespace antisway {

template <>
const FieldTable<HoistLoopConfig>& fields<HoistLoopConfig>() {
  using C = HoistLoopConfig;
  static const FieldTable<HoistLoopConfig> table{
      "HoistLoopConfig",
      "The hoist position loop: rope-length reference fed forward, the measured length fed back.",
      {
          real_field<&C::bandwidth>("bandwidth", "rad/s", Range::open_closed(0.0, 1000.0),
                                    "the loop's poles (force mode: a triple pole near -bandwidth)"),
          real_field<&C::damping>("damping", "", Range::open_closed(0.0, 10.0), "damping ratio of the force mode's PD part"),
      }};
  return table;
}

ConfigStatus HoistLoopConfig::validate() const { return check_fields(*this); }

HoistLoop::HoistLoop(const HoistLoopConfig& config, const CraneParams& crane, const HoistParams& hoist, DriveMode mode,
                     double T)
    : config_(config), mode_(mode), T_(T) {
  throw_if(config.validate());
  throw_if(crane.validate());
  throw_if(hoist.validate());
  if (!Range::positive().contains(T))
    throw ConfigError(ConfigStatus::violation("HoistLoop", "T", T, Range::positive().describe()));
  mass_ = crane.m1 + crane.m2 + hoist.drum_inertia;
  weight_ = (crane.m1 + crane.m2) * crane.g;
}

HoistCommand HoistLoop::update(const HoistSample& r, double length, double rate, bool brake_open) noexcept {
  // A length no rope has (<= 0 or beyond the lengths' 1000 m range) is a dropout like NaN, a
  // rate beyond kMaxAbsRate is taken as the reference's like NaN: no wild reading becomes a force.
  // The held command says so (status, count): a caller that sees only the force could not tell
  // a hold from a loop at rest.
  if (!(length > 0.0 && length <= kMaxAbsPosition)) {
    ++dropouts_;
    HoistCommand held = last_;
    held.status = HoistLoopStatus::kLengthDropout;
    return held;
  }
  const double e = r.length - length;
  const double ed = std::abs(rate) <= kMaxAbsRate ? r.rate - rate : 0.0;
  const double w = config_.bandwidth;
  HoistCommand c;
  c.intended_speed = r.rate;
  if (mode_ == DriveMode::kSpeed) {
    const bool parked = !brake_open && r.rate == 0.0 && r.acc == 0.0;
    c.value = parked ? 0.0 : r.rate + w * e;
  } else {
    if (brake_open) integral_ += e * T_;
    c.value = mass_ * (r.acc + 2.0 * config_.damping * w * ed + w * w * e + w * w * w / 3.0 * integral_) - weight_;
  }
  last_ = c;
  return c;
}

}  // namespace antisway
