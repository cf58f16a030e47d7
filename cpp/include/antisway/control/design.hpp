// Every controller's gains from the nominal crane, the control period and the drive's force
// limit (docs/controllers.md, "Design from the crane"). One rule per gain, written here once:
//
//   similarity    the paper's crane (Table 1) is the prototype; a crane of slow swing frequency
//                 w and axis masses m_x, m_y is its dynamically similar image under the time
//                 scale rho = w / w_lab and the mass scale mu = min(m_x, m_y) / 25 kg, at the
//                 same g. A gain of unit kg^a s^-b scales as mu^a rho^b; then each controller
//                 asks the same of the crane, in its own time and mass, as Table 1 of the lab's.
//   TDE inertia   M_const = 0.7 kg mu on both axes (the TDE lag gamma = M / m per sample kept);
//                 ASMC-TDE on a drive with a lag or rate limit: at least 2 m T k per axis, k the
//                 surface's rate in the layer the drive gives (surface_rate), at most m: the
//                 TDE's loop M / (m T) twice the surface loop acting through it (the most
//                 damped loop behind the drive's lag)
//   SMC surface   Gamma, K [1/s] times rho; Lambda [m/s^2] unchanged; boundary layer [m/s] / rho
//   TDE-LQR       Q = [400 rho^4, 40 rho^2, 200, 200, 20 / rho^2, 20 / rho^2], R = 1, the first
//                 two on the payload's position and speed (tde_lqr_state_weights)
//   shaped PID    the loop m_a s^2 + Kd s + Kp at 5 rho rad/s, damping 0.9; Ki = 0.8 rho Kp
//   estimator     acceleration noise 0.01 / sqrt(rho), angular 0.02 rho^1.5, force 10 mu sqrt(rho)
//   drive         every controller's ActuatorLimit is the drive's max_force, rate_limit and lag
//                 (the TDE laws' model of the drive: docs/controllers.md, "TDE on the applied force")
// On the lab crane rho = mu = 1 exactly, so the design is Table 1 and this project's defaults to
// the last bit.
#pragma once

#include "antisway/export.h"

#include <string>
#include <vector>

#include "antisway/control/controller.hpp"
#include "antisway/control/estimator.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

/// One designed gain and the rule behind it.
///
/// Attributes
/// ----------
/// family : str
///     'asmc_tde', 'smc_sac', 'tde_lqr', 'shaped_pd' or 'estimator'.
/// field : str
///     The configuration field it sets.
/// value : list of float
/// rule : str
///     The rule, as a sentence with its numbers.
struct ANTISWAY_API DesignRule {
  std::string family;  // "asmc_tde", "smc_sac", "tde_lqr", "shaped_pd", "estimator"
  std::string field;
  std::vector<double> value;
  std::string rule;
};

/// Every controller's configuration designed from a nominal crane.
///
/// Attributes
/// ----------
/// frequency_ratio : float
///     rho = w / w_lab, w the slow swing frequency of the undamped nominal pendulum.
/// mass_ratio : float
///     mu = min(m_x, m_y) / 25 kg.
/// slow_frequency : float
///     w [rad/s].
/// asmc_tde, smc_sac : SlidingModeConfig
/// tde_lqr : TdeLqrConfig
/// shaped_pd : ShapedPdConfig
/// acceleration_noise, angular_noise, force_noise : float
///     The Kalman filter's designed process noise densities.
/// rules : list of DesignRule
struct ANTISWAY_API ControllerDesign {
  double frequency_ratio = 1.0;  // rho = w / w_lab, w the slow swing mode of the undamped nominal
  double mass_ratio = 1.0;       // mu = min(m_x, m_y) / 25 kg
  double slow_frequency = 0.0;   // w [rad/s]
  SlidingModeConfig asmc_tde;
  SlidingModeConfig smc_sac;
  TdeLqrConfig tde_lqr;
  ShapedPdConfig shaped_pd;
  // The Kalman filter's process noise densities (EstimatorConfig fields of the same names).
  double acceleration_noise = 0.01, angular_noise = 0.02, force_noise = 10.0;
  std::vector<DesignRule> rules;
};

/// Return the slow swing mode's natural frequency of the undamped pendulum [rad/s] (axis x).
///
/// Parameters
/// ----------
/// nominal : CraneParams
///
/// Returns
/// -------
/// float
ANTISWAY_API double slow_swing_frequency(const CraneParams& nominal);

/// Design every controller from the nominal crane (docs/controllers.md, "Design from the crane").
///
/// Parameters
/// ----------
/// nominal : CraneParams
///     The crane the controllers are built for.
/// T : float, optional
///     Control period [s].
/// max_force : sequence of 2 floats, optional
///     The drive's force limit per axis [N] (default: none).
/// actuator : ActuatorConfig, optional
///     The drive: every controller's limit is its max_force, rate_limit and lag (the model of the
///     drive the TDE laws predict the applied force from). Not together with ``max_force``.
///
/// Returns
/// -------
/// ControllerDesign
///     On the lab crane (CraneParams()) the configurations equal Table 1 and this project's defaults.
///
/// Raises
/// ------
/// ConfigError
///     A value out of range (nominal, T, max_force not > 0; inf is no limit), or a design a
///     controller refuses (e.g. TDE-LQR's Riccati check).
ANTISWAY_API ControllerDesign design_controllers(const CraneParams& nominal, double T,
                                                 const Vec2& max_force = Vec2::Constant(
                                                     std::numeric_limits<double>::infinity()));

// Every controller's limit from the drive it commands: the drive's force limit, and its rate limit
// and lag as the model of the drive from which the TDE-based laws predict the force applied.
ANTISWAY_API ActuatorLimit drive_limit(const ActuatorConfig& actuator) noexcept;

// The design for the drive `actuator` (e.g. a SimulationConfig's actuator): every controller's
// limit is drive_limit(actuator). Throws ConfigError as above, and for an invalid actuator.
ANTISWAY_API ControllerDesign design_controllers(const CraneParams& nominal, double T, const ActuatorConfig& actuator);

/// Return the estimator configuration with the process noise densities designed for its nominal
/// crane (the rest kept).
///
/// Parameters
/// ----------
/// config : EstimatorConfig
///
/// Returns
/// -------
/// EstimatorConfig
ANTISWAY_API EstimatorConfig with_designed_noise(EstimatorConfig config);

}  // namespace antisway
