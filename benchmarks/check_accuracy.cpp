// Accuracy of the fast paths of cpp/src/dynamics.cpp, through the public API only:
//   1. the inline sin/cos kernels (all tiers) against long-double sinl/cosl, |x| <= 8.5 rad;
//   2. the inline friction tanh against tanhl over its whole range;
//   3. forward_dynamics (Schur complement + 2x2 blocks) against a plain 6x6 Eigen LLT solve of
//      M qdd = F - c - G - D - U_f built from mass_matrix/coriolis/gravity/resistance, on
//      random states, and its residual;
//   4. the singular-chart detection at |th2| = pi/2 and |th4| = pi/2.
// Prints the worst errors; exit status 1 if any bound is exceeded. `make bench` runs it.
#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <random>

#include "antisway/model/dynamics.hpp"

namespace {

using namespace antisway;

double ulps(double got, long double ref) {
  const double r = static_cast<double>(ref);
  if (r == 0.0) return got == 0.0 ? 0.0 : 1e300;
  const double ulp = std::nextafter(std::abs(r), INFINITY) - std::abs(r);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / ulp);
}

// sin(x) = G[th1] / ((m1+m2) g l1) with th2 = 0; cos(x) = M(y, th2) / ((m1+m2) l1) with th2 = x.
// The unit parameters make both scalings exact.
struct TrigSweep {
  double worst_sin = 0, worst_cos = 0, at_sin = 0, at_cos = 0;
  long n = 0;
  void check(const CraneParams& p, double x) {
    Vec6 q = Vec6::Zero();
    q[kTh1] = x;
    const double s = gravity(p, q)[kTh1];
    q.setZero();
    q[kTh2] = x;
    const double c = mass_matrix(p, q)(kY, kTh2);
    const double es = ulps(s, sinl(static_cast<long double>(x))), ec = ulps(c, cosl(static_cast<long double>(x)));
    if (es > worst_sin) worst_sin = es, at_sin = x;
    if (ec > worst_cos) worst_cos = ec, at_cos = x;
    ++n;
  }
};

}  // namespace

int main() {
  bool ok = true;

  // ---- 1. sin, cos ----
  CraneParams unit;
  unit.m1 = 0.5;
  unit.m2 = 0.5;
  unit.g = 1.0;
  unit.l1 = 1.0;
  unit.l2 = 1.0;
  TrigSweep ts;
  for (double x = -8.5; x <= 8.5; x += 1.7e-6) ts.check(unit, x);
  for (double x = 1e-300; x < 8.5; x *= 1.0007) {
    ts.check(unit, x);
    ts.check(unit, -x);
  }
  std::printf("sin, cos  : %ld angles in |x| <= 8.5 rad: worst %.2f ulp (sin, x = %.6g), %.2f ulp (cos, x = %.6g)\n",
              ts.n, ts.worst_sin, ts.at_sin, ts.worst_cos, ts.at_cos);
  ok &= ts.worst_sin <= 2.0 && ts.worst_cos <= 2.0;

  // ---- 2. tanh of the friction law: U_x = f_rx tanh(xd / eps_x) with f_rx = eps_x = 1 ----
  CraneParams fr;
  fr.f_rx = 1.0;
  fr.eps_x = 1.0;
  fr.k_rx = 0.0;
  fr.d_x = 0.0;
  double worst_tanh = 0, at_tanh = 0;
  long nt = 0;
  auto tanh_check = [&](double x) {
    Vec6 qd = Vec6::Zero();
    qd[kX] = x;
    const double e = ulps(resistance(fr, qd)[kX], tanhl(static_cast<long double>(x)));
    if (e > worst_tanh) worst_tanh = e, at_tanh = x;
    ++nt;
  };
  for (double x = -30.0; x <= 30.0; x += 3e-6) tanh_check(x);
  for (double x = 1e-300; x < 30.0; x *= 1.0007) {
    tanh_check(x);
    tanh_check(-x);
  }
  {
    Vec6 qd = Vec6::Zero();
    qd[kX] = std::nan("");
    const bool nan_ok = std::isnan(resistance(fr, qd)[kX]);
    qd[kX] = -0.0;
    const bool zero_ok = resistance(fr, qd)[kX] == 0.0;
    std::printf("tanh      : %ld arguments in |x| <= 30: worst %.2f ulp (x = %.6g); NaN %s, -0 %s\n", nt, worst_tanh,
                at_tanh, nan_ok ? "propagates" : "LOST", zero_ok ? "ok" : "WRONG");
    ok &= worst_tanh <= 3.0 && nan_ok && zero_ok;
  }

  // ---- 3. forward dynamics against a plain 6x6 LLT solve ----
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst_sol = 0, worst_res = 0;
  const int n_states = 20000;
  for (int k = 0; k < n_states; ++k) {
    CraneParams p;
    if (k % 2) {  // randomised parameters, as tests/python/test_symbolic.py does
      p.M1 = 32.5 + 27.5 * U(rng);
      p.M2 = 50.0 + 40.0 * U(rng);
      p.m1 = 10.25 + 9.75 * U(rng);
      p.m2 = 10.25 + 9.75 * U(rng);
      p.l1 = 1.6 + 1.4 * U(rng);
      p.l2 = 0.8 + 0.7 * U(rng);
    }
    Vec6 q, qd, D;
    const double amax = (k % 3 == 0) ? 0.06 : (k % 3 == 1 ? 0.25 : 1.45);  // every trig tier
    for (int i = 0; i < 6; ++i) {
      q[i] = i < 2 ? 5.0 * U(rng) : amax * U(rng);
      qd[i] = 3.0 * U(rng);
      D[i] = 5.0 * U(rng);
    }
    if (k % 8 == 1) qd.head<2>() *= 0.02;  // inside the tanh band
    const Vec2 F(50.0 * U(rng), 50.0 * U(rng));
    Vec6 qdd;
    if (forward_dynamics(p, q, qd, F, D, qdd) != DynamicsStatus::kOk) {
      std::printf("forward_dynamics failed at a regular state\n");
      return 1;
    }
    const Mat6 M = mass_matrix(p, q);
    Vec6 rhs = -(coriolis(p, q, qd) + gravity(p, q) + D + resistance(p, qd));
    rhs[kX] += F[0];
    rhs[kY] += F[1];
    const Vec6 ref = Eigen::LLT<Mat6>(M).solve(rhs);
    worst_sol = std::fmax(worst_sol, (qdd - ref).cwiseAbs().maxCoeff() / std::fmax(1.0, ref.cwiseAbs().maxCoeff()));
    const double scale = std::fmax(1.0, std::fmax(rhs.cwiseAbs().maxCoeff(), M.cwiseAbs().maxCoeff() * qdd.cwiseAbs().maxCoeff()));
    worst_res = std::fmax(worst_res, (M * qdd - rhs).cwiseAbs().maxCoeff() / scale);
  }
  std::printf("forward   : %d random states (angles up to 1.45 rad, random parameters): |qdd - LLT| <= %.2e relative, "
              "residual <= %.2e\n", n_states, worst_sol, worst_res);
  ok &= worst_sol <= 1e-12 && worst_res <= 1e-13;

  // ---- 4. singular chart ----
  int singular = 0;
  for (int which : {kTh2, kTh4})
    for (double sgn : {1.0, -1.0}) {
      Vec6 q = Vec6::Zero(), qdd = Vec6::Constant(42.0);
      q[which] = sgn * 1.5707963267948966;
      const DynamicsStatus st = forward_dynamics(CraneParams{}, q, Vec6::Zero(), Vec2::Zero(), Vec6::Zero(), qdd);
      singular += st == DynamicsStatus::kSingularMassMatrix && qdd == Vec6::Constant(42.0);
    }
  Vec6 qn = Vec6::Zero(), qdd;
  qn[kTh1] = std::nan("");
  const bool nonfinite = forward_dynamics(CraneParams{}, qn, Vec6::Zero(), Vec2::Zero(), Vec6::Zero(), qdd) ==
                         DynamicsStatus::kNonFinite;
  std::printf("singular  : %d of 4 charts (th2, th4 = +-pi/2) reported singular, output untouched; NaN angle -> %s\n",
              singular, nonfinite ? "non-finite" : "WRONG");
  ok &= singular == 4 && nonfinite;

  std::printf("%s\n", ok ? "accuracy: all within bounds" : "accuracy: BOUND EXCEEDED");
  return ok ? 0 : 1;
}
