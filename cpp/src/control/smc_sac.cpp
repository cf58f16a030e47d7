#include "antisway/control/smc_sac.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

#include "antisway/model/dynamics.hpp"

namespace antisway {

SmcSac::SmcSac(SmcSacReading reading, const SlidingModeConfig& config)
    : reading_(reading), config_(config), tde_(config.T, config.acceleration), guard_(config.faults, config.limit, config.T) {
  config_.throw_if_invalid();
}

void SmcSac::reset() noexcept {
  tde_.reset();
  guard_.reset();
}

// Finds F with P qdd(F) = w, P = [I_2, -L], L qdd_u = qdd_lu, qdd(F) = M^-1 (B F - n),
// n = c + G + U_f of the nominal model: (P M^-1 B) F = w + P M^-1 n.
bool SmcSac::model_force(const Measurement& m, const Vec2& w, Vec2& force, Vec2& qdd_a) const noexcept {
  const CraneParams& p = config_.nominal;
  DynamicsTerms t;
  compute_terms(p, m.q, m.qd, t);
  Eigen::Matrix<double, 6, 3> rhs = Eigen::Matrix<double, 6, 3>::Zero();
  rhs(kX, 0) = 1.0;
  rhs(kY, 1) = 1.0;
  rhs.col(2) = t.c + t.G + t.Uf;
  const Eigen::LLT<Mat6> llt(t.M);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::Matrix<double, 6, 3> X = llt.solve(rhs);
  Eigen::Matrix<double, 2, 6> P = Eigen::Matrix<double, 2, 6>::Zero();
  P(0, kX) = 1.0;
  P(1, kY) = 1.0;
  P(0, kTh1) = -p.l1;
  P(0, kTh3) = -p.l2;
  P(1, kTh2) = -p.l1;
  P(1, kTh4) = -p.l2;
  const Eigen::Matrix<double, 2, 3> PX = P * X;
  const Mat2 A = PX.leftCols<2>();
  const double scale = A.cwiseAbs().maxCoeff();
  if (!(std::abs(A.determinant()) > 1e-12 * scale * scale)) return false;
  force = A.inverse() * (w + PX.col(2));  // 2x2 closed form, no allocation
  const Vec6 qdd = X.leftCols<2>() * force - X.col(2);
  qdd_a = Vec2(qdd[kX], qdd[kY]);
  return true;
}

ControlStatus SmcSac::update(const Measurement& m, const ReferenceSample& reference, double time,
                          ControlOutput& out) noexcept {
  const SlidingModeConfig& c = config_;
  return guarded_update(guard_, tde_, m, reference, time, out,
                        [&](const ReferenceSample& r, const Vec6& qdd_est, Vec2& force) noexcept {
                          const SurfaceTerms st = sliding_surface(m, r, c.Gamma, c.nominal.l1, c.nominal.l2);
                          const Vec2 sw = switching_term(st.s, c.switching, c.boundary_layer);
                          // Everything of u = qdd_ac - Lambda_s sw - K_s s except qdd_lu.
                          const Vec2 w = r.acc - c.Gamma.cwiseProduct(st.ed) - c.Lambda.cwiseProduct(sw) -
                                         c.K.cwiseProduct(st.s);
                          out.s = st.s;
                          out.e = st.e;
                          out.e_a = st.e_a;
                          if (reading_ == SmcSacReading::kModel) {
                            Vec2 qdd_a;
                            if (!model_force(m, w, force, qdd_a)) return MeasurementFault::kModelSingular;
                            out.f_hat = force - c.M_const.cwiseProduct(qdd_a);  // f_a of eq. 6 as the model sees it
                          } else {
                            force = c.M_const.cwiseProduct(w + lumped_swing(qdd_est, c.nominal.l1, c.nominal.l2));
                            out.f_hat = Vec2::Zero();
                          }
                          return MeasurementFault::kNone;
                        });
}

}  // namespace antisway
