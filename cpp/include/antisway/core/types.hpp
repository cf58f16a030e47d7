// Fixed-size Eigen aliases shared by the whole library.
#pragma once

#include "antisway/export.h"

#include <Eigen/Core>

namespace antisway {

using Vec2 = Eigen::Matrix<double, 2, 1>;
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat2 = Eigen::Matrix<double, 2, 2>;
using Mat4 = Eigen::Matrix<double, 4, 4>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat8 = Eigen::Matrix<double, 8, 8>;

// Generalised coordinates, in this order everywhere: q = [x, y, th1, th2, th3, th4].
enum Coord : int { kX = 0, kY = 1, kTh1 = 2, kTh2 = 3, kTh3 = 4, kTh4 = 5 };

// The caps every door shares (a scenario, Plant, OnlineReference, the FMUs, the C ABI), also
// FaultPolicy's default plausibility bounds:
inline constexpr double kMaxAbsPosition = 1e3;  // |x|, |y|, a goal, a reference start [m]: a runway is shorter than 1 km
inline constexpr double kMaxAbsRate = 1e2;      // an initial |rate| [m/s, rad/s], a jog |velocity| [m/s]

// Position and velocity of the 6-DOF crane.
/// The initial state of a run (SimulationConfig.initial); the simulator checks its
/// positions and angles against the run's limits.
struct ANTISWAY_API State {
  Vec6 q = Vec6::Zero();
  Vec6 qd = Vec6::Zero();
};

}  // namespace antisway
