// The configuration tree: the children of every configuration beside its leaf fields (the
// nested configurations and the lists of records), as Drake's Serialize() lists a struct's
// members. Together with the field tables (fields<Owner>()) this is the whole tree from
// SimulationConfig down to each number; the Python binding, its dict reader and
// docs/configuration.md are derived from it.
//
//   std::apply([](const auto&... c) { (visit(c), ...); }, Children<SimulationConfig>::list());
#pragma once

#include <tuple>

#include "antisway/control/controller.hpp"
#include "antisway/control/estimator.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/sim/simulation.hpp"

namespace antisway {

namespace tree_detail {

// limit, faults and nominal: the children every controller configuration has.
template <class Cfg>
auto controller_children(const char* nominal_doc) {
  return std::make_tuple(Child<Cfg, ActuatorLimit>{"limit", "actuator limit per axis", &Cfg::limit},
                         Child<Cfg, FaultPolicy>{"faults", "plausibility bounds and the hold-then-latch policy",
                                                 &Cfg::faults},
                         Child<Cfg, CraneParams>{"nominal", nominal_doc, &Cfg::nominal});
}

}  // namespace tree_detail

template <>
struct Children<SlidingModeConfig> {
  static auto list() {
    return tree_detail::controller_children<SlidingModeConfig>(
        "the controller's nominal plant: l1, l2 enter q_lu; SMC-SAC 'model' uses all of it");
  }
};

template <>
struct Children<TdeLqrConfig> {
  static auto list() {
    return tree_detail::controller_children<TdeLqrConfig>(
        "the controller's nominal plant: m1, m2, l1, l2, g, d_1 .. d_4 set the LQR gain");
  }
};

template <>
struct Children<ShapedPdConfig> {
  static auto list() {
    using C = ShapedPdConfig;
    return std::tuple_cat(std::make_tuple(Child<C, ShaperConfig>{"shaper", "the input shaper on the reference", &C::shaper}),
                          tree_detail::controller_children<C>(
                              "the controller's nominal plant: l1, l2, m1, m2, d_1 .. d_4 set the shaper, the masses "
                              "and friction the feed-forward"));
  }
};

template <>
struct Children<EstimatorConfig> {
  static auto list() {
    return std::make_tuple(Child<EstimatorConfig, CraneParams>{"nominal", "the plant model the Kalman filter is built on",
                                                               &EstimatorConfig::nominal});
  }
};

template <>
struct Children<ReferenceConfig> {
  static auto list() {
    using C = ReferenceConfig;
    return std::make_tuple(ChildList<C, Move>{"moves", "goals for the reference generator, in order of their time",
                                              &C::moves, static_cast<std::size_t>(kMaxMoves)},
                           Child<C, ReferenceLimits>{"limits", "limits for the moves whose duration is derived",
                                                     &C::limits});
  }
};

template <>
struct Children<SimulationConfig> {
  static auto list() {
    using C = SimulationConfig;
    return std::make_tuple(
        Child<C, CraneParams>{"plant", "the true plant (may differ from the controller's nominal one)", &C::plant},
        Child<C, State>{"initial", "the initial state of the plant (angles below divergence_angle)", &C::initial},
        Child<C, Disturbance>{"disturbance", "external disturbance D(t) (a dict is read as Disturbance.to_dict() gives it)",
                              &C::disturbance},
        Child<C, ReferenceConfig>{"reference", "the reference generator's start, moves and limits", &C::reference},
        Child<C, SensorConfig>{"sensors", "what the sensors read of the plant (default: ideal)", &C::sensors},
        Child<C, EstimatorConfig>{"estimator", "what turns the readings into the controller's q, qd (default: truth)",
                                  &C::estimator},
        Child<C, ActuatorConfig>{"actuator", "what the drives make of the command (default: ideal)", &C::actuator},
        Child<C, SimulationHoist>{"hoist", "the hoist: its parameters, drive and position loop", &C::hoist},
        Child<C, OperatorConfig>{"operator", "the operator's commands and the fault reaction", &C::operator_input},
        Child<C, EnvelopeConfig>{"envelope", "travel limits, rope range and no-go zones (default: not in use)",
                                 &C::envelope});
  }
};

template <>
struct Children<OperatorConfig> {
  static auto list() {
    return std::make_tuple(ChildList<OperatorConfig, OperatorCommand>{
        "commands", "joystick speeds, micro-speed, inching, the mode and the stops, in order of their time",
        &OperatorConfig::commands, static_cast<std::size_t>(kMaxOperatorCommands)});
  }
};

template <>
struct Children<EnvelopeConfig> {
  static auto list() {
    return std::make_tuple(ChildList<EnvelopeConfig, EnvelopeZone>{
        "zones", "no-go zones the payload stays above", &EnvelopeConfig::zones, static_cast<std::size_t>(kMaxZones)});
  }
};

template <>
struct Children<SimulationHoist> {
  static auto list() {
    using H = SimulationHoist;
    return std::make_tuple(
        Child<H, HoistParams>{"params", "drum inertia, friction and the rope-length range", &H::params},
        Child<H, HoistDriveConfig>{"drive", "what the hoist drive makes of the loop's command (default: ideal)", &H::drive},
        Child<H, HoistLoopConfig>{"loop", "the hoist position loop", &H::loop});
  }
};

}  // namespace antisway
