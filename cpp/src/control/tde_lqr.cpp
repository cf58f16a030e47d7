#include "antisway/control/tde_lqr.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "antisway/control/lqr.hpp"

namespace antisway {

template <>
const FieldTable<TdeLqrConfig>& fields<TdeLqrConfig>() {
  using C = TdeLqrConfig;
  static const FieldTable<TdeLqrConfig> table{
      "TdeLqrConfig",
      "TDE-LQR: the TDE inner loop of ASMC-TDE under an LQR outer loop on the linearised swing.",
      {
          real_field<&C::T>("T", "s", Range::closed(kTdeLqrMinPeriod, kTdeLqrMaxPeriod),
                            "control period the controller is designed for (DARE at this T)"),
          real_field<&C::M_const>("M_const", "kg", Range::positive(),
                                  "nominal inertia of the TDE inner loop at T = 2 ms; at T it is M_const (T / 2 ms) sqrt(s(T)), s = tde_lqr_period_scale"),
          real_field<&C::Q>("Q", "", Range::positive(),
                            "LQR weights per sample on [payload position error e_a + l1 th_hook + l2 th_payload, its rate, th_hook, th_payload, thd_hook, thd_payload] at T = 2 ms; at T the four swing weights are times s(T) = tde_lqr_period_scale(T)"),
          real_field<&C::R>("R", "", Range::positive(), "LQR weight per sample on the commanded acceleration"),
          choice_field<&C::acceleration>("acceleration", {"velocity_difference", "position_second_difference"},
                                         "how the TDE estimates the accelerations it cannot measure"),
          real_field<&C::rope_range>("rope_range", "m", Range::non_negative(),
                                     "[shortest, longest] hook rope the gain is designed for (a grid of designs, interpolated at the measured length), 0 < shortest < longest; [0, 0]: no range, the single design at nominal l1"),
      }};
  return table;
}

ConfigStatus TdeLqrConfig::validate() const {
  if (auto c = check_fields(*this); !c.ok()) return c;
  for (auto c : {limit.validate(), faults.validate(), nominal.validate()})
    if (!c.ok()) return c;
  return check_rope_range("TdeLqrConfig", rope_range);
}

void TdeLqrConfig::throw_if_invalid() const { throw_if(validate()); }

void pendulum_axis_model(const CraneParams& p, Mat6x6& A, Vec6& B) {
  const double mA = p.m1 + p.m2;
  Mat2 Muu;
  Muu << mA * p.l1 * p.l1, p.m2 * p.l1 * p.l2, p.m2 * p.l1 * p.l2, p.m2 * p.l2 * p.l2;
  const Vec2 Mua(mA * p.l1, p.m2 * p.l2);
  const Mat2 KG = Vec2(mA * p.g * p.l1, p.m2 * p.g * p.l2).asDiagonal();
  const Mat2 D = Vec2(p.d_1, p.d_3).asDiagonal();  // the y-axis has d_2, d_4; defaults are equal
  const Mat2 Minv = Muu.inverse();
  A.setZero();
  A(0, 1) = 1.0;
  A.block<2, 2>(2, 4) = Mat2::Identity();
  A.block<2, 2>(4, 2) = -Minv * KG;
  A.block<2, 2>(4, 4) = -Minv * D;
  B.setZero();
  B[1] = 1.0;
  B.segment<2>(4) = -Minv * Mua;
}

double tde_lqr_period_scale(double T) noexcept {
  const double ratio = T / kTdeLqrReferencePeriod;
  return ratio <= 1.0 ? 1.0 : std::pow(ratio, kTdeLqrStiffeningExponent);
}

Mat6x6 tde_lqr_state_weights(const Vec6& Q, const CraneParams& p) {
  Vec6 position, speed;  // the payload's linearised position and speed error in z
  position << 1.0, 0.0, p.l1, p.l2, 0.0, 0.0;
  speed << 0.0, 1.0, 0.0, 0.0, p.l1, p.l2;
  Mat6x6 W = (Vec6() << 0.0, 0.0, Q[2], Q[3], Q[4], Q[5]).finished().asDiagonal();
  W += Q[0] * position * position.transpose() + Q[1] * speed * speed.transpose();
  return W;
}

void PayloadReference::reset() noexcept {
  last_acc_.setZero();
  primed_ = false;
}

void PayloadReference::advance(const ReferenceSample& r, double T) noexcept {
  jerk_ = primed_ ? Vec2((r.acc - last_acc_) / T) : Vec2::Zero();
  last_acc_ = r.acc;
  primed_ = true;
}

Vec6 PayloadReference::state(const ReferenceSample& r, int axis, double lean_length, double g) const noexcept {
  const int hook = axis, payload = 2 + axis;
  Vec6 ref;
  ref << r.pos[axis], r.vel[axis], r.swing_angle[hook], r.swing_angle[payload], r.swing_rate[hook],
      r.swing_rate[payload];
  if (ref.tail<4>().cwiseAbs().maxCoeff() > 0.0) return ref;  // the reference plans its own swing
  const double a = r.acc[axis], j = jerk_[axis];
  ref[0] += lean_length * a / g;
  ref[1] += lean_length * j / g;
  ref.segment<2>(2).setConstant(-a / g);
  ref.tail<2>().setConstant(-j / g);
  return ref;
}

double moving_mass(const CraneParams& p, int axis) noexcept { return (axis == 0 ? p.M1 : p.M2) + p.m1 + p.m2; }

void tde_lqr_axis_model(const CraneParams& p, double T, double gamma, Mat7x7& Phi, Vec7& G) {
  Mat6x6 A;
  Vec6 B;
  pendulum_axis_model(p, A, B);
  Eigen::MatrixXd Ad, Bd;
  zero_order_hold(A, B, T, Ad, Bd);
  // a_k = (1 - gamma) a_{k-1} + gamma v_k drives the sampled swing; x_7 = a_{k-1}.
  Phi.setZero();
  Phi.topLeftCorner<6, 6>() = Ad;
  Phi.block<6, 1>(0, 6) = (1.0 - gamma) * Bd.col(0);
  Phi(6, 6) = 1.0 - gamma;
  G.head<6>() = gamma * Bd.col(0);
  G[6] = gamma;
}

TdeLqr::TdeLqr(const TdeLqrConfig& config)
    : config_(config), tde_(config.T, config.acceleration), guard_(config.faults, config.limit, config.T) {
  config_.throw_if_invalid();
  const double T = config_.T;
  const double stiffening = tde_lqr_period_scale(T);
  // The LQR's gains grow as the square root of its weights (K ~ sqrt(Q / R)), so the outer loop
  // stiffened by s(T) in its weights is sqrt(s(T)) faster; the inner loop keeps pace with it by
  // the same factor. Stiffening it by s(T) itself overdrives it: Scenario 1's 10 ms peak force
  // 38.0 N against 27.4 N (bound 33.9 N; docs/controllers.md, "TDE-LQR").
  M_ = config_.M_const * (T / kTdeLqrReferencePeriod * std::sqrt(stiffening));
  Q_ = config_.Q;
  Q_.tail<4>() *= stiffening;
  for (int axis = 0; axis < 2; ++axis) K_.row(axis) = design_gain(config_.nominal, axis);
  if (has_rope_range(config_.rope_range)) {
    rope_nodes_ = rope_grid(config_.rope_range[0], config_.rope_range[1]);
    rope_gains_.resize(rope_nodes_.size() * 14);
    for (std::size_t k = 0; k < rope_nodes_.size(); ++k) {
      CraneParams p = config_.nominal;
      p.l1 = rope_nodes_[k];
      Eigen::Map<Eigen::Matrix<double, 2, 7>> Kk(rope_gains_.data() + 14 * k);
      for (int axis = 0; axis < 2; ++axis) Kk.row(axis) = design_gain(p, axis);
    }
  }
  tde_.set_drive(config_.limit.rate_limit, config_.limit.lag);
}

Eigen::Matrix<double, 1, 7> TdeLqr::design_gain(const CraneParams& nominal, int axis) {
  const double T = config_.T;
  CraneParams p = nominal;
  if (axis == 1) {  // the y-plane's own air damping
    p.d_1 = p.d_2;
    p.d_3 = p.d_4;
  }
  gamma_[axis] = M_[axis] / moving_mass(p, axis);
  // The inner loop a_k = (1 - gamma) a_{k-1} + gamma v_k is stable for 0 < gamma < 2 (the
  // TDE stability condition |1 - M / m| < 1 on the nominal plant).
  if (!(gamma_[axis] < 2.0)) {
    char rule[160];
    std::snprintf(rule, sizeof rule,
                  "< %.6g kg so that M_const (T / 2 ms) sqrt(s(T)) stays below twice the moving mass %.6g kg",
                  2.0 * moving_mass(p, axis) * kTdeLqrReferencePeriod / (T * std::sqrt(tde_lqr_period_scale(T))),
                  moving_mass(p, axis));
    throw ConfigError(ConfigStatus::violation("TdeLqrConfig", "M_const[" + std::to_string(axis) + "]",
                                              config_.M_const[axis], rule));
  }
  Mat7x7 Phi;
  Vec7 G;
  tde_lqr_axis_model(p, T, gamma_[axis], Phi, G);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(7, 7);
  Q.topLeftCorner(6, 6) = tde_lqr_state_weights(Q_, p);  // no weight on the delivered acceleration
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, config_.R);
  const Eigen::MatrixXd Phid = Phi, Gd = G;
  // A weight set for which the Riccati equation has no stabilising solution, or whose solve is
  // not accurate, is a configuration error of those weights, reported as such.
  auto fail = [&](const std::string& why) {
    char at[96];
    if (p.l1 == config_.nominal.l1)
      std::snprintf(at, sizeof at, " at T = %.6g s, axis %c", T, axis == 0 ? 'x' : 'y');
    else  // a node of the rope range
      std::snprintf(at, sizeof at, " at T = %.6g s, axis %c, l1 = %.6g m", T, axis == 0 ? 'x' : 'y', p.l1);
    return ConfigError(ConfigStatus::sentence("TdeLqrConfig", "Q, R",
                                              "admit no stabilising discrete LQR solution" + std::string(at) + " (" +
                                                  why + ")"));
  };
  Eigen::MatrixXd X;
  try {
    X = solve_dare(Phid, Gd, Q, R);
  } catch (const std::exception& e) {  // invalid_argument, or an eigensolver failing on extreme weights
    throw fail(e.what());
  }
  const double residual = dare_residual(Phid, Gd, Q, R, X);
  if (p.l1 == config_.nominal.l1) residual_[axis] = residual;
  if (!(residual <= 1e-9)) throw fail("relative Riccati residual " + format_value(residual) + " > 1e-09");
  const Eigen::MatrixXd GX = Gd.transpose() * X;
  const Eigen::MatrixXd K = (R + GX * Gd).ldlt().solve(GX * Phid);
  const Mat7x7 closed = Phi - G * K;
  // A defensive check: the DARE's stabilising solution (its residual checked above) gives a
  // stable loop, so no configuration is known to reach it; the rule is tested in lqr.
  if (!K.allFinite() || !schur_stable(closed))
    throw fail("closed-loop spectral radius " + format_value(spectral_radius(closed)));
  return K.row(0);
}

Eigen::Matrix<double, 2, 7> TdeLqr::gain_at(double l1) const noexcept {
  if (rope_nodes_.empty()) return K_;
  const RopeGridPoint at = locate_rope_length(rope_nodes_, l1);
  const Eigen::Map<const Eigen::Matrix<double, 2, 7>> lo(rope_gains_.data() + 14 * at.index),
      hi(rope_gains_.data() + 14 * (at.index + 1));
  return (1.0 - at.weight) * lo + at.weight * hi;
}

void TdeLqr::reset() noexcept {
  rope_.reset();
  payload_.reset();
  speed_.reset();
  tde_.reset();
  guard_.reset();
}

ControlStatus TdeLqr::update(const Measurement& m, const ReferenceSample& reference, double time,
                          ControlOutput& out) noexcept {
  const ControlStatus status = guarded_update(guard_, tde_, m, reference, time, out,
                        [&](const ReferenceSample& r, const Vec6& qdd, Vec2& force) noexcept {
                          // Today's gain without a measured length (bit for bit), else the scheduled one.
                          const double l1 = rope_.length(m, config_.nominal.l1);
                          const Eigen::Matrix<double, 2, 7> K = rope_.measured() ? gain_at(l1) : K_;
                          payload_.advance(r, config_.T);
                          const double lean = l1 + config_.nominal.l2;
                          Vec2 v;
                          for (int axis = 0; axis < 2; ++axis) {
                            const int hook = kTh1 + axis, payload = kTh3 + axis;
                            const Vec6 ref = payload_.state(r, axis, lean, config_.nominal.g);
                            Vec7 z;
                            z << m.q[axis] - ref[0], m.qd[axis] - ref[1], m.q[hook] - ref[2], m.q[payload] - ref[3],
                                m.qd[hook] - ref[4], m.qd[payload] - ref[5], qdd[axis] - r.acc[axis];
                            const double feedback = K.row(axis).dot(z);
                            out.s[axis] = feedback;  // the outer loop's correction, logged in place of a surface
                            v[axis] = r.acc[axis] - feedback;
                          }
                          speed_.advance(m, v, config_.T);
                          const Vec2 qdd_a(qdd[kX], qdd[kY]);
                          const Vec2 f_hat = tde_.acting_force(m) - M_.cwiseProduct(qdd_a);
                          force = f_hat + M_.cwiseProduct(v);
                          out.e_a = Vec2(m.q[kX] - r.pos[0], m.q[kY] - r.pos[1]);
                          out.e = out.e_a;
                          out.f_hat = f_hat;
                          return MeasurementFault::kNone;
                        });
  out.speed = speed_.output(status);
  return status;
}

}  // namespace antisway
