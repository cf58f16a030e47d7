#include "antisway/control/tde_lqr.hpp"

#include <Eigen/LU>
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
          real_field<&C::T>("T", "s", Range::closed(1e-5, 1.0), "control period the controller is designed for"),
          real_field<&C::M_const>("M_const", "kg", Range::positive(), "nominal inertia of the TDE inner loop"),
          real_field<&C::Q>("Q", "", Range::positive(),
                            "LQR state weights on [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload]"),
          real_field<&C::R>("R", "", Range::positive(), "LQR weight on the commanded acceleration"),
          choice_field<&C::acceleration>("acceleration", {"velocity_difference", "position_second_difference"},
                                         "how the TDE estimates the accelerations it cannot measure"),
      }};
  return table;
}

ConfigStatus TdeLqrConfig::validate() const {
  if (auto c = check_fields(*this); !c.ok()) return c;
  for (auto c : {limit.validate(), faults.validate(), nominal.validate()})
    if (!c.ok()) return c;
  return {};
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

TdeLqr::TdeLqr(const TdeLqrConfig& config)
    : config_(config), tde_(config.T, config.acceleration), guard_(config.faults, config.limit, config.T) {
  config_.throw_if_invalid();
  for (int axis = 0; axis < 2; ++axis) {
    CraneParams p = config_.nominal;
    if (axis == 1) {  // the y-plane's own air damping
      p.d_1 = p.d_2;
      p.d_3 = p.d_4;
    }
    Mat6x6 A;
    Vec6 B;
    pendulum_axis_model(p, A, B);
    const Eigen::MatrixXd Q = config_.Q.asDiagonal();
    const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, config_.R);
    // A weight set for which the Riccati equation has no stabilising solution is a
    // configuration error of those weights, reported as such.
    try {
      const Eigen::MatrixXd K = lqr_gain(A, B, Q, R);
      K_.row(axis) = K.row(0);
    } catch (const std::exception& e) {  // invalid_argument, or the eigensolver failing on extreme weights
      throw ConfigError(ConfigStatus::sentence("TdeLqrConfig", "Q, R",
                                               std::string("admit no stabilising LQR solution (") + e.what() + ")"));
    }
  }
}

void TdeLqr::reset() noexcept {
  tde_.reset();
  guard_.reset();
}

ControlStatus TdeLqr::update(const Measurement& m, const ReferenceSample& reference, double time,
                          ControlOutput& out) noexcept {
  return guarded_update(guard_, tde_, m, reference, time, out,
                        [&](const ReferenceSample& r, const Vec6& qdd, Vec2& force) noexcept {
                          Vec2 v;
                          for (int axis = 0; axis < 2; ++axis) {
                            const int hook = kTh1 + axis, payload = kTh3 + axis;
                            Vec6 z;
                            z << m.q[axis] - r.pos[axis], m.qd[axis] - r.vel[axis], m.q[hook], m.q[payload],
                                m.qd[hook], m.qd[payload];
                            const double feedback = K_.row(axis).dot(z);
                            out.s[axis] = feedback;  // the outer loop's correction, logged in place of a surface
                            v[axis] = r.acc[axis] - feedback;
                          }
                          const Vec2 qdd_a(qdd[kX], qdd[kY]);
                          const Vec2 f_hat = tde_.previous_force() - config_.M_const.cwiseProduct(qdd_a);
                          force = f_hat + config_.M_const.cwiseProduct(v);
                          out.e_a = Vec2(m.q[kX] - r.pos[0], m.q[kY] - r.pos[1]);
                          out.e = out.e_a;
                          out.f_hat = f_hat;
                          return MeasurementFault::kNone;
                        });
}

}  // namespace antisway
