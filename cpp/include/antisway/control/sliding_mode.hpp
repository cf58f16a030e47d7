// Pieces shared by the sliding-mode controllers: their configuration, the sliding surface of
// eq. 7-9 and the switching function.
#pragma once

#include "antisway/export.h"

#include "antisway/control/controller.hpp"
#include "antisway/control/reference.hpp"
#include "antisway/control/sample_guard.hpp"
#include "antisway/control/tde.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

enum class Switching : int {
  kSign = 0,        // sign(s), as in the paper
  kSaturation = 1,  // sat(s / phi): a boundary layer of width phi against chattering
};

// Configuration of ASMC-TDE (eq. 10) and SMC-SAC (eq. 25); the defaults are Table 1's ASMC-TDE gains.
/// Used by AsmcTde and SmcSac; smc_sac_defaults() gives the baseline's gains.
struct ANTISWAY_API SlidingModeConfig {
  Vec2 Gamma = Vec2(12.0, 15.0);    // sliding surface matrix
  Vec2 M_const = Vec2(0.7, 0.7);    // nominal mass matrix of the actuated subsystem
  Vec2 Lambda = Vec2(1.5, 2.5);     // switching gain
  Vec2 K = Vec2(5.0, 10.0);         // linear gain
  double T = 0.002;                 // sampling period [s]
  Switching switching = Switching::kSign;
  Vec2 boundary_layer = Vec2(0.05, 0.05);  // phi of sat(s / phi), used with kSaturation
  AccelerationEstimate acceleration = AccelerationEstimate::kVelocityDifference;
  ActuatorLimit limit;
  FaultPolicy faults;
  // Nominal plant: l1, l2 enter q_lu; SMC-SAC's model reading uses all of it (D unknown).
  CraneParams nominal;

  ConfigStatus validate() const;
  void throw_if_invalid() const;
};
// The gains, T and the choices; limit, faults and nominal have tables of their own.
template <>
ANTISWAY_API const FieldTable<SlidingModeConfig>& fields<SlidingModeConfig>();
/// Return Table 1's ASMC-TDE gains, with overrides (the same as the constructor).
///
/// C++ takes no overrides: it returns the gains.
///
/// Parameters
/// ----------
/// **kwargs
///     Fields to change, as for the constructor.
///
/// Returns
/// -------
/// SlidingModeConfig
///     Gamma = (12, 15), Lambda = (1.5, 2.5), K = (5, 10), M_const = (0.7, 0.7), T = 0.002 s, with
///     the overrides applied.
///
/// Raises
/// ------
/// ConfigError
///     If a value is out of range or of the wrong type, or for an unknown keyword.
ANTISWAY_API SlidingModeConfig asmc_tde_defaults();
/// Return the SMC-SAC baseline's gains (eq. 25), with overrides.
///
/// C++ takes no overrides: it returns the gains.
///
/// Parameters
/// ----------
/// **kwargs
///     Fields to change, as for the constructor.
///
/// Returns
/// -------
/// SlidingModeConfig
///     Lambda_s = (10, 13), K_s = (5, 10), the other fields as for ASMC-TDE, with the overrides
///     applied.
///
/// Raises
/// ------
/// ConfigError
///     If a value is out of range or of the wrong type, or for an unknown keyword.
SlidingModeConfig smc_sac_defaults();  // Lambda_s = diag(10, 13), K_s = diag(5, 10)

// Errors of eq. 7-9 at one sample.
struct ANTISWAY_API SurfaceTerms {
  Vec2 e_a;     // q_a - q_r
  Vec2 e;       // q_a - q_r - q_lu
  Vec2 ed;      // its rate
  Vec2 s;       // ed + Gamma e
};
// q_lu = [l1 th1 + l2 th3, l1 th2 + l2 th4].
inline Vec2 lumped_swing(const Vec6& q, double l1, double l2) noexcept {
  return Vec2(l1 * q[kTh1] + l2 * q[kTh3], l1 * q[kTh2] + l2 * q[kTh4]);
}
ANTISWAY_API SurfaceTerms sliding_surface(const Measurement& m, const ReferenceSample& r, const Vec2& Gamma,
                             double l1, double l2) noexcept;
ANTISWAY_API Vec2 switching_term(const Vec2& s, Switching kind, const Vec2& boundary_layer) noexcept;

// The switching function a law runs on its drive (config.limit's lag and rate_limit;
// docs/controllers.md, "TDE on the applied force"). Per axis the boundary layer is at least
//   lag tau:  phi = Lambda / (1 / (4 tau) - K): inside the layer the surface obeys
//             s' = -(K + Lambda / phi) s behind the drive's lag, tau s'' + s' + k s = 0, which
//             is critically damped at k = 1 / (4 tau); a larger k rings at the drive's own
//             bandwidth, where its rate limit cannot follow (inf: K alone is that fast);
//   rate R:   phi = m Lambda^2 / R (m the nominal moving mass): at the layer's edge the switching
//             asks for the acceleration Lambda at the rate ~ Lambda^2 / phi, a force rate the
//             drive then delivers.
// On an ideal drive (lag 0, rate inf) the configuration's switching, unchanged.
struct ANTISWAY_API SwitchingLaw {
  Switching kind;
  Vec2 boundary_layer;
};
//
// Through the TDE (ASMC-TDE, whose force is the integrator of eq. 12 acting through the drive)
// the whole surface loop is held to the drive: K + Lambda / phi <= drive_surface_limit(), i.e.
// phi = Lambda / (limit - K) (inf where K alone reaches the limit: no switching term).
enum class SurfaceLoop : int {
  kDirect = 0,      // the force follows from the surface directly (SMC-SAC)
  kThroughTde = 1,  // the force is the TDE's integrator acting through the drive (ASMC-TDE)
};
ANTISWAY_API SwitchingLaw drive_switching(const SlidingModeConfig& config, SurfaceLoop loop = SurfaceLoop::kDirect);

// The fastest surface loop s' = -k s the drive lets a TDE law run, per axis: the smaller of
//   lag tau:  1 / (4 tau), the loop behind the lag critically damped;
//   rate R:   R / (m Lambda), m the nominal moving mass: inside the layer the switching force
//             m Lambda s / phi changes at m Lambda k at the layer's edge, which the drive delivers
//             only up to its rate limit (the rate rule above counts only the switching's own
//             rate Lambda / phi, not the whole loop's k).
// inf on an ideal drive.
ANTISWAY_API Vec2 drive_surface_limit(const SlidingModeConfig& config);

// The rate k of the surface's loop s' = -k s per axis inside the layer drive_switching() gives:
// K + Lambda / phi (K where the layer is infinite, i.e. no switching term; inf where the law
// switches with sign(s), a layer of zero width).
ANTISWAY_API Vec2 surface_rate(const SlidingModeConfig& config, SurfaceLoop loop = SurfaceLoop::kDirect);

}  // namespace antisway
