// The LQR solver and the TDE-LQR swing-damping controller.
#include <gtest/gtest.h>

#include <cstdio>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/lqr.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/sim/simulation.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

TEST(Lqr, CareResidualAndStability) {
  const CraneParams p;
  Mat6x6 A;
  Vec6 B;
  pendulum_axis_model(p, A, B);
  const Eigen::MatrixXd Q = TdeLqrConfig{}.Q.asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const Eigen::MatrixXd X = solve_care(A, B, Q, R);
  const Eigen::MatrixXd Ad = A, Bd = B;
  const Eigen::MatrixXd res = Ad.transpose() * X + X * Ad - X * Bd * Bd.transpose() * X + Q;
  EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-8 * X.cwiseAbs().maxCoeff());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(X).eigenvalues().minCoeff(), 0.0);
  const Eigen::MatrixXd K = lqr_gain(A, B, Q, R);
  const Eigen::MatrixXd Acl = Ad - Bd * K;
  EXPECT_LT(Eigen::EigenSolver<Eigen::MatrixXd>(Acl).eigenvalues().real().maxCoeff(), -0.1);
}

// care_residual measures the equation: rounding-small at the solution, large away from it
// (the scalar xdot = u, q = 4, r = 9 of the next test: X = 6 exactly; at X = 5 the residual
// is (0 - 25/9 + 4) / (0 + 25/9 + 4) = 0.18).
TEST(Lqr, CareResidualMeasuresTheEquation) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Zero(1, 1), B = Eigen::MatrixXd::Ones(1, 1);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Constant(1, 1, 4.0), R = Eigen::MatrixXd::Constant(1, 1, 9.0);
  EXPECT_EQ(care_residual(A, B, Q, R, Eigen::MatrixXd::Constant(1, 1, 6.0)), 0.0);
  EXPECT_NEAR(care_residual(A, B, Q, R, Eigen::MatrixXd::Constant(1, 1, 5.0)), (4.0 - 25.0 / 9.0) / (4.0 + 25.0 / 9.0),
              1e-15);
  // With A in it: xdot = x + u, q = 3, r = 1 gives 2 X - X^2 + 3 = 0, X = 3; at X = 2 the
  // residual is (4 - 4 + 3) / (2 * 2 + 4 + 3) = 3 / 11 (A'X and its transpose both count).
  const Eigen::MatrixXd A1 = Eigen::MatrixXd::Ones(1, 1), Q3 = Eigen::MatrixXd::Constant(1, 1, 3.0);
  EXPECT_EQ(care_residual(A1, B, Q3, B, Eigen::MatrixXd::Constant(1, 1, 3.0)), 0.0);
  EXPECT_NEAR(care_residual(A1, B, Q3, B, Eigen::MatrixXd::Constant(1, 1, 2.0)), 3.0 / 11.0, 1e-15);
}

TEST(Lqr, KnownScalarSolution) {
  // xdot = u, Q = q, R = r: X = sqrt(q r), K = sqrt(q / r).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(1, 1), B = Eigen::MatrixXd::Ones(1, 1);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Constant(1, 1, 4.0), R = Eigen::MatrixXd::Constant(1, 1, 9.0);
  EXPECT_NEAR(solve_care(A, B, Q, R)(0, 0), 6.0, 1e-12);
  EXPECT_NEAR(lqr_gain(A, B, Q, R)(0, 0), 2.0 / 3.0, 1e-12);
}

TEST(Lqr, RejectsUncontrollableWeights) {
  // An unstable mode the input cannot reach: no stabilising solution.
  Eigen::MatrixXd A(2, 2);
  A << 1.0, 0.0, 0.0, 1.0;
  Eigen::MatrixXd B(2, 1);
  B << 1.0, 0.0;
  EXPECT_THROW(solve_care(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1)), std::invalid_argument);
}

// Every inconsistent shape is refused on its own, by the continuous and the discrete solver
// (each condition of the shape checks is needed: one wrong dimension among right ones).
TEST(Lqr, EachInconsistentShapeIsRefused) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2), B = Eigen::MatrixXd::Ones(2, 1),
                        Q = Eigen::MatrixXd::Identity(2, 2), R = Eigen::MatrixXd::Identity(1, 1);
  const Eigen::MatrixXd A23 = Eigen::MatrixXd::Zero(2, 3), B31 = Eigen::MatrixXd::Ones(3, 1),
                        Q32 = Eigen::MatrixXd::Identity(3, 2), Q23 = Eigen::MatrixXd::Identity(2, 3),
                        R21 = Eigen::MatrixXd::Ones(2, 1), R12 = Eigen::MatrixXd::Ones(1, 2);
  struct Bad {
    const Eigen::MatrixXd &a, &b, &q, &r;
    const char* what;
  };
  const Bad cases[] = {{A23, B, Q, R, "A not square"}, {A, B31, Q, R, "B rows"}, {A, B, Q32, R, "Q rows"},
                       {A, B, Q23, R, "Q cols"},       {A, B, Q, R21, "R rows"}, {A, B, Q, R12, "R cols"}};
  auto message = [](auto&& solve) -> std::string {
    try {
      solve();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  for (const Bad& c : cases) {
    EXPECT_NE(message([&] { solve_care(c.a, c.b, c.q, c.r); }).find("inconsistent matrix shapes"), std::string::npos)
        << c.what;
    EXPECT_NE(message([&] { solve_dare(c.a, c.b, c.q, c.r); }).find("inconsistent matrix shapes"), std::string::npos)
        << c.what;
  }
  EXPECT_NO_THROW(solve_dare(0.5 * A, B, Q, R));
  // A non-finite entry in any one of the four matrices alone, refused by that rule.
  for (int which = 0; which < 4; ++which) {
    Eigen::MatrixXd a = 0.5 * A, b = B, q = Q, r = R;
    Eigen::MatrixXd* bad[4] = {&a, &b, &q, &r};
    (*bad[which])(0, 0) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NE(message([&] { solve_care(a, b, q, r); }).find("non-finite entries"), std::string::npos) << which;
    EXPECT_NE(message([&] { solve_dare(a, b, q, r); }).find("non-finite entries"), std::string::npos) << which;
  }
}

TEST(Lqr, DareKnownScalarSolution) {
  // x+ = 2x + u, Q = R = 1: X = 4X - 4X^2/(1 + X) + 1 -> X^2 - 4X - 1 = 0, X = 2 + sqrt(5);
  // K = 2X / (1 + X).
  const Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, 2.0), B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Constant(1, 1, 1.0), R = Q;
  const double X = 2.0 + std::sqrt(5.0);
  EXPECT_NEAR(solve_dare(A, B, Q, R)(0, 0), X, 1e-12 * X);
  EXPECT_NEAR(dlqr_gain(A, B, Q, R)(0, 0), 2.0 * X / (1.0 + X), 1e-12);
}

// The DARE is homogeneous in (X, Q, R): weights scaled by s give s X and the same gain. The
// doubling's stopping rule is relative to the size of X, so a solution of size 1e-20 is found as
// accurately as one of size 1.
TEST(Lqr, DareIsSolvedAsAccuratelyAtAnyScaleOfTheWeights) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, 2.0), B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const double X = 2.0 + std::sqrt(5.0);
  for (const double scale : {1e-20, 1e-8, 1.0, 1e8, 1e20}) {
    const Eigen::MatrixXd W = Eigen::MatrixXd::Constant(1, 1, scale);
    EXPECT_NEAR(solve_dare(A, B, W, W)(0, 0), scale * X, 1e-12 * scale * X) << scale;
    EXPECT_NEAR(dlqr_gain(A, B, W, W)(0, 0), 2.0 * X / (1.0 + X), 1e-12) << scale;
  }
}

// With no state weight and a Schur-stable A, doing nothing is optimal: X = 0 and K = 0. The
// doubling's iterates are then exactly 0 from the start, a change of 0 on a solution of size 0,
// which is converged (the stopping rule is change <= 1e-15 size, not <).
TEST(Lqr, DareWithoutStateWeightOnAStableSystemIsZero) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0.5, 0.1, 0.0, -0.3;
  B << 0.0, 1.0;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(2, 2), R = Eigen::MatrixXd::Identity(1, 1);
  EXPECT_EQ(solve_dare(A, B, Q, R), Eigen::MatrixXd::Zero(2, 2));
  EXPECT_EQ(dlqr_gain(A, B, Q, R), Eigen::MatrixXd::Zero(1, 2));
}

// dare_residual is ||res||_F over the sum of the four terms' norms (lqr.hpp), here on the scalar
// DARE above with X off its solution, against that formula written out for scalars.
TEST(Lqr, DareResidualIsTheStatedRelativeNorm) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, 2.0), B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Constant(1, 1, 1.0), R = Q;
  for (const double x : {0.5, 2.0 + std::sqrt(5.0), 10.0}) {
    const double axa = 4.0 * x, corr = (2.0 * x) * (2.0 * x) / (1.0 + x), q = 1.0;
    const double want = std::abs(axa - x - corr + q) / (axa + x + corr + q);
    EXPECT_NEAR(dare_residual(A, B, Q, R, Eigen::MatrixXd::Constant(1, 1, x)), want, 1e-15) << x;
  }
  EXPECT_LE(dare_residual(A, B, Q, R, solve_dare(A, B, Q, R)), 1e-15);
}

// zero_order_hold refuses an A that is not square and a B of other rows, each alone.
TEST(Lqr, ZeroOrderHoldRefusesEachInconsistentShape) {
  Eigen::MatrixXd Ad, Bd;
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2), B = Eigen::MatrixXd::Ones(2, 1);
  const Eigen::MatrixXd A23 = Eigen::MatrixXd::Zero(2, 3), B31 = Eigen::MatrixXd::Ones(3, 1);
  for (const auto& [a, b] : {std::pair{A23, B}, std::pair{A, B31}}) {
    try {
      zero_order_hold(a, b, 0.002, Ad, Bd);
      ADD_FAILURE() << "accepted " << a.rows() << "x" << a.cols() << ", " << b.rows() << "x" << b.cols();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("inconsistent matrix shapes"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(zero_order_hold(A, B, 0.002, Ad, Bd));
  // and a period that is not > 0 and finite, each kind alone.
  for (const double T : {0.0, -0.002, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    try {
      zero_order_hold(A, B, T, Ad, Bd);
      ADD_FAILURE() << "accepted T = " << T;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("T must be > 0 and finite"), std::string::npos) << e.what();
    }
  }
}

// The spectral radius against eigenvalues known in closed form (a rotation scaled by r has
// eigenvalues r e^{+-i phi}; a triangular matrix, its diagonal), and stability strictly inside
// the unit circle: the TDE-LQR design's closed-loop check is this rule.
TEST(Lqr, SpectralRadiusAndSchurStability) {
  auto rotation = [](double r, double phi) {
    Eigen::MatrixXd A(2, 2);
    A << r * std::cos(phi), -r * std::sin(phi), r * std::sin(phi), r * std::cos(phi);
    return A;
  };
  for (const double r : {0.5, 0.999, 1.0, 1.001, 1.2, 3.0}) {
    EXPECT_NEAR(spectral_radius(rotation(r, 0.7)), r, 1e-14 * r) << r;
    EXPECT_EQ(schur_stable(rotation(r, 0.7)), r < 1.0) << r;
  }
  Eigen::MatrixXd T(3, 3);
  T << 0.2, 5.0, -7.0, 0.0, -0.9, 3.0, 0.0, 0.0, 0.4;
  EXPECT_NEAR(spectral_radius(T), 0.9, 1e-14);
  EXPECT_TRUE(schur_stable(T));
  T(1, 1) = -1.0;  // on the unit circle: marginal, not asymptotically stable
  EXPECT_FALSE(schur_stable(T));
  EXPECT_EQ(spectral_radius(Eigen::MatrixXd(0, 0)), 0.0);
  EXPECT_TRUE(schur_stable(Eigen::MatrixXd(0, 0)));
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(2, 2);
  N(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(schur_stable(N));
  EXPECT_THROW(spectral_radius(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
}

TEST(Lqr, DareOnTheAugmentedModelsAcrossPeriods) {
  // The real 7-state design models: residual to rounding, closed loop inside the unit circle,
  // and the gain the controller holds is the gain of that solve.
  for (double T : {0.001, 0.002, 0.004, 0.006, 0.008, 0.010}) {
    TdeLqrConfig c;
    c.T = T;
    const TdeLqr lqr(c);
    for (int axis = 0; axis < 2; ++axis) {
      EXPECT_LT(lqr.riccati_residual()[axis], 1e-12) << "T = " << T;
      Mat7x7 Phi;
      Vec7 G;
      CraneParams p = c.nominal;
      tde_lqr_axis_model(p, T, lqr.lag_gain()[axis], Phi, G);
      if (axis == 0) {
        const Mat7x7 closed = Phi - G * lqr.gain().row(0);
        EXPECT_LT(closed.eigenvalues().cwiseAbs().maxCoeff(), 1.0) << "T = " << T;
      }
      const double s = T <= 0.002 ? 1.0 : std::pow(T / 0.002, 0.75);  // the rule in T
      EXPECT_NEAR(lqr.inertia()[axis], 0.7 * T / 0.002 * std::sqrt(s), 1e-14);
      EXPECT_NEAR(lqr.lag_gain()[axis], lqr.inertia()[axis] / moving_mass(c.nominal, axis), 1e-15);
    }
  }
}

TEST(Lqr, ZeroOrderHoldOfADoubleIntegrator) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, 2), B = Eigen::MatrixXd::Zero(2, 1), Ad, Bd;
  A(0, 1) = 1.0;
  B(1, 0) = 1.0;
  const double T = 0.01;
  zero_order_hold(A, B, T, Ad, Bd);
  EXPECT_NEAR(Ad(0, 1), T, 1e-16);
  EXPECT_NEAR(Bd(0, 0), 0.5 * T * T, 1e-17);
  EXPECT_NEAR(Bd(1, 0), T, 1e-16);
}

TEST(TdeLqr, PeriodOutsideTheSupportedRangeIsAConfigError) {
  for (double T : {0.0005, 0.011, 0.1}) {
    TdeLqrConfig c;
    c.T = T;
    const ConfigStatus st = c.validate();
    ASSERT_FALSE(st.ok()) << T;
    EXPECT_NE(st.message.find("TdeLqrConfig.T"), std::string::npos) << st.message;
    EXPECT_NE(st.message.find("in [0.001, 0.01]"), std::string::npos) << st.message;
    EXPECT_THROW(TdeLqr{c}, ConfigError);
  }
}

TEST(TdeLqr, FailedRiccatiSolveNamesTheWeights) {
  TdeLqrConfig c;
  c.Q = Vec6::Constant(1e300);  // in range, but the doubling overflows (G H = 1e600)
  c.R = 1e-300;
  try {
    TdeLqr lqr(c);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("TdeLqrConfig.Q, R"), std::string::npos) << msg;
    EXPECT_NE(msg.find("at T = 0.002 s, axis x ("), std::string::npos) << msg;  // x, designed first
  }
  TdeLqrConfig heavy;
  heavy.M_const = Vec2(60.0, 1.0);  // 60 kg at 2 ms > twice the 25 kg moving mass of x
  try {
    TdeLqr lqr(heavy);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("TdeLqrConfig.M_const[0]"), std::string::npos) << e.what();
  }
}

TEST(TdeLqr, ConfigValidationNamesField) {
  TdeLqrConfig c;
  c.Q[3] = -1.0;
  const ConfigStatus st = c.validate();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message.find("Q[3]"), std::string::npos) << st.message;
  EXPECT_THROW(TdeLqr{c}, std::invalid_argument);
}

struct RunStats {
  double max_transport_error = 0, max_late_swing = 0, final_error = 0;
  Vec2 peak_force = Vec2::Zero();
};

RunStats run_scenario1(Controller& c) {
  const double T = c.period();
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.initial.q << 0, 0, 0.052, 0.052, 0.052, 0.052;
  cfg.disturbance = Disturbance::paper_harmonic();
  SimulationLog log(cfg.num_samples(T));
  const SimulationSummary sum = simulate(cfg, c, log.view());
  EXPECT_EQ(sum.status, SimulationStatus::kCompleted) << c.name() << " at T = " << T;
  RunStats r;
  for (std::int64_t k = 0; k < sum.samples; ++k) {
    for (int j = 0; j < 2; ++j) {
      const double e = std::abs(log.q[k * 6 + j] - log.q_ref[k * 2 + j]);
      if (log.t[k] <= 30.0) r.max_transport_error = std::max(r.max_transport_error, e);
      if (log.t[k] > 40.0)
        r.max_late_swing = std::max({r.max_late_swing, std::abs(log.q[k * 6 + 2 + j]), std::abs(log.q[k * 6 + 4 + j])});
      r.peak_force[j] = std::max(r.peak_force[j], std::abs(log.force[k * 2 + j]));
    }
  }
  const std::int64_t n = sum.samples - 1;
  r.final_error = std::max(std::abs(log.q[n * 6] - 3.0), std::abs(log.q[n * 6 + 1] - 3.0));
  return r;
}

// TDE-LQR commands speed too (commands_speed()): through a speed-commanded drive, which applies
// only out.speed, the paper's move still reaches its goal. Measured: final error 9.5e-14 m.
TEST(TdeLqr, ASpeedCommandedDriveFollowsItsSpeedOutput) {
  TdeLqr lqr;
  ASSERT_TRUE(lqr.commands_speed());
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.actuator.mode = DriveMode::kSpeed;
  SimulationLog log(cfg.num_samples(lqr.period()));
  const SimulationSummary sum = simulate(cfg, lqr, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  const std::int64_t n = sum.samples - 1;
  const double err = std::max(std::abs(log.q[n * 6] - 3.0), std::abs(log.q[n * 6 + 1] - 3.0));
  std::printf("[ speed drive ] final position error %.3g m after %.1f s\n", err, sum.t_end);
  EXPECT_LT(err, 1e-3);  // 3 m if the drive were given no speed
}

TEST(TdeLqr, Scenario1MeetsTheSwingTargets) {
  // Measured (defaults): transport error 0.020 m, swing after 40 s 4e-5 rad, final error < 1e-5 m,
  // peak force (13.9, 24.9) N against ASMC-TDE's (22.6, 119.0) N.
  TdeLqr lqr;
  AsmcTde asmc;
  const RunStats a = run_scenario1(asmc), l = run_scenario1(lqr);
  EXPECT_LT(l.max_late_swing, 0.005);
  EXPECT_LT(l.max_transport_error, 0.04);
  EXPECT_LT(l.final_error, 0.005);
  EXPECT_LE(l.peak_force[0], 1.5 * a.peak_force[0]);
  EXPECT_LE(l.peak_force[1], 1.5 * a.peak_force[1]);
  EXPECT_GT(a.max_late_swing, 10.0 * l.max_late_swing);  // ASMC-TDE leaves the swing ringing
}

TEST(TdeLqr, Scenario1MeetsTheTargetsAtEveryPeriod) {
  // The targets of issue 11 at T = 1 ... 10 ms, plant step T/4, the same weights, stiffened by
  // the rule above 2 ms (the inner loop by sqrt(s(T))): ASMC-TDE at 2 ms peaks at (22.6, 119) N;
  // TDE-LQR's x peak at 10 ms is 27.4 N (Python sweep), inside the 33.9 N bound (38.0 N when the
  // inner loop stiffened by s(T) itself).
  AsmcTde asmc;
  const RunStats a = run_scenario1(asmc);
  for (double T : {0.001, 0.002, 0.004, 0.006, 0.008, 0.010}) {
    TdeLqrConfig c;
    c.T = T;
    TdeLqr lqr(c);
    const RunStats l = run_scenario1(lqr);
    EXPECT_LT(l.max_late_swing, 0.005) << "T = " << T;
    EXPECT_LT(l.max_transport_error, 0.04) << "T = " << T;
    EXPECT_LT(l.final_error, 0.005) << "T = " << T;
    EXPECT_LE(l.peak_force[0], 1.5 * a.peak_force[0]) << "T = " << T;
    EXPECT_LE(l.peak_force[1], 1.5 * a.peak_force[1]) << "T = " << T;
  }
}

TEST(TdeLqr, DesignStiffensAboveTheReferencePeriodOnly) {
  // s(T) = max(1, T / 2 ms)^0.75 scales the four swing weights and sqrt(s(T)) the inner loop's inertia;
  // at 1-2 ms the design is that of the weights as given, bit for bit.
  for (double T : {0.001, 0.0015, 0.002, 0.0025, 0.003, 0.004, 0.006, 0.008, 0.010}) {
    TdeLqrConfig c;
    c.T = T;
    const TdeLqr lqr(c);
    const double s = T <= 0.002 ? 1.0 : std::pow(T / 0.002, 0.75);
    EXPECT_EQ(tde_lqr_period_scale(T) == 1.0, T <= 0.002) << "T = " << T;
    EXPECT_NEAR(tde_lqr_period_scale(T), s, 1e-15 * s) << "T = " << T;
    for (int i = 0; i < 2; ++i) EXPECT_EQ(lqr.design_weights()[i], c.Q[i]) << "T = " << T;
    for (int i = 2; i < 6; ++i) EXPECT_NEAR(lqr.design_weights()[i], c.Q[i] * s, 1e-13 * c.Q[i] * s) << "T = " << T;
    for (int a = 0; a < 2; ++a)
      EXPECT_NEAR(lqr.inertia()[a], c.M_const[a] * T / 0.002 * std::sqrt(s), 1e-14 * s) << "T = " << T;
  }
  TdeLqrConfig at2;
  EXPECT_EQ(TdeLqr(at2).inertia(), at2.M_const);
  EXPECT_EQ(TdeLqr(at2).design_weights(), at2.Q);
}

// Each axis is designed on its own plane's air damping: the y gain of a crane whose y-plane
// damping (d_2, d_4) differs from the x-plane's (d_1, d_3) is the x gain of a crane given the
// y-plane's damping on x, bit for bit (equal moving masses and inertias, so nothing else differs).
// The inner loop's lag gain gamma = M / m must be below 2: exactly 2 (M_const twice the moving
// mass at the reference period) is refused, the double below it accepted.
TEST(TdeLqr, ALagGainOfExactlyTwoIsRefused) {
  TdeLqrConfig c;
  const double m = c.nominal.M1 + c.nominal.m1 + c.nominal.m2;
  c.M_const[0] = 2.0 * m;
  EXPECT_THROW(TdeLqr{c}, ConfigError);
  c.M_const[0] = std::nextafter(2.0 * m, 0.0);
  const TdeLqr lqr(c);
  EXPECT_LT(lqr.lag_gain()[0], 2.0);
}

TEST(TdeLqr, TheYAxisIsDesignedOnTheYPlanesDamping) {
  TdeLqrConfig c;
  c.nominal.M2 = c.nominal.M1;
  c.M_const[1] = c.M_const[0];
  c.nominal.d_1 = 0.05, c.nominal.d_3 = 0.07, c.nominal.d_2 = 0.3, c.nominal.d_4 = 0.2;
  TdeLqrConfig x_with_y = c;
  x_with_y.nominal.d_1 = 0.3, x_with_y.nominal.d_3 = 0.2;
  const Eigen::Matrix<double, 1, 7> y = TdeLqr(c).gain().row(1), x = TdeLqr(x_with_y).gain().row(0);
  EXPECT_EQ(y, x);
  EXPECT_NE(y, TdeLqr(c).gain().row(0));  // and the planes' damping does change the gain
}

TEST(TdeLqr, InertiaBoundNamesTheStiffenedRule) {
  // At 10 ms the inertia is M_const x 5 x sqrt(3.34): M_const = 6 kg puts it past twice the 25 kg
  // moving mass, which is refused with the bound on M_const that the rule implies.
  TdeLqrConfig c;
  c.T = 0.010;
  c.M_const = Vec2(6.0, 0.7);
  try {
    TdeLqr lqr(c);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("M_const[0]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s(T)"), std::string::npos) << e.what();
    // The bound: 2 x 25 kg x (2 ms / 10 ms) / 5^0.375, written out here.
    char bound[64];
    std::snprintf(bound, sizeof bound, "< %.6g kg", 2.0 * 25.0 * 0.2 / std::pow(5.0, 0.375));
    EXPECT_NE(std::string(e.what()).find(bound), std::string::npos) << e.what() << " / " << bound;
  }
}

// The logged tracking error of TDE-LQR is q_a - r.pos on both axes.
TEST(TdeLqr, LoggedErrorIsPositionMinusReference) {
  TdeLqr lqr;
  Measurement m;
  m.q[kX] = 0.3, m.q[kY] = -0.4;
  ReferenceSample r;
  r.pos = Vec2(0.1, 0.25);
  ControlOutput out;
  ASSERT_EQ(lqr.update(m, r, 0.0, out), ControlStatus::kOk);
  EXPECT_DOUBLE_EQ(out.e_a[0], 0.3 - 0.1);
  EXPECT_DOUBLE_EQ(out.e_a[1], -0.4 - 0.25);
  EXPECT_EQ(out.e, out.e_a);
}

// TdeLqrConfig::validate() checks its own fields and then each nested configuration: an
// invalid limit, fault policy or nominal model alone is refused, naming that owner's field.
TEST(TdeLqr, EachNestedConfigurationIsValidated) {
  EXPECT_TRUE(TdeLqrConfig{}.validate().ok());
  TdeLqrConfig c;
  c.limit.max_force = Vec2(-1.0, 10.0);
  EXPECT_EQ(c.validate().owner, "ActuatorLimit");
  c = TdeLqrConfig{};
  c.faults.max_abs_angle = -1.0;
  EXPECT_EQ(c.validate().owner, "FaultPolicy");
  c = TdeLqrConfig{};
  c.nominal.l1 = -1.0;
  EXPECT_EQ(c.validate().owner, "CraneParams");
  EXPECT_EQ(c.validate().field, "l1");
}

// The swing model of TDE-LQR's design against the plant's own terms at rest, with l1 != 1 and
// every mass, length and damping distinct (`mA l1 l1` -> `mA l1 / l1` survived: all tests had
// l1 = 1). Independent computation: M0 th'' + M_ua a + K th + D th' = 0 with M0, M_ua from
// mass_matrix(), K and D central differences of gravity() and resistance() (exact up to
// rounding for D, O(h^2) for K: tolerance 1e-7 relative).
TEST(TdeLqr, TdeLqrSwingModelMatchesThePlantLinearisedAtRest) {
  CraneParams p;
  p.l1 = 2.5;
  p.l2 = 0.7;
  p.m1 = 4.0;
  p.m2 = 6.0;
  p.g = 9.81;
  p.d_1 = 0.03;
  p.d_3 = 0.07;
  Mat6x6 A;
  Vec6 B;
  pendulum_axis_model(p, A, B);
  const int u[2] = {2, 4};  // th1, th3: the swing of the x-axis
  const Mat6 M0 = mass_matrix(p, Vec6::Zero());
  Mat2 Muu, K, D;
  Vec2 Mua;
  const double h = 1e-6;
  for (int r = 0; r < 2; ++r) {
    Mua[r] = M0(u[r], 0);
    for (int c = 0; c < 2; ++c) {
      Muu(r, c) = M0(u[r], u[c]);
      Vec6 dq = Vec6::Zero();
      dq[u[c]] = h;
      K(r, c) = (gravity(p, dq)[u[r]] - gravity(p, -dq)[u[r]]) / (2 * h);
      D(r, c) = (resistance(p, dq)[u[r]] - resistance(p, -dq)[u[r]]) / (2 * h);
    }
  }
  const Mat2 Minv = Muu.inverse();
  const Mat2 AK = -Minv * K, AD = -Minv * D;
  const Vec2 BA = -Minv * Mua;
  for (int r = 0; r < 2; ++r) {
    EXPECT_NEAR(B[4 + r], BA[r], 1e-7 * BA.cwiseAbs().maxCoeff()) << r;
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(A(4 + r, 2 + c), AK(r, c), 1e-7 * AK.cwiseAbs().maxCoeff()) << r << c;
      EXPECT_NEAR(A(4 + r, 4 + c), AD(r, c), 1e-7 * AD.cwiseAbs().maxCoeff()) << r << c;
    }
  }
  // The rest is kinematics, exactly: e_a' = ed_a, ed_a' = a (the input), th' = thd. (A(0, 1)
  // = 1.5 survived: the gain is compared with scipy on the same model, and Scenario 1 met its
  // targets with the wrong design.)
  Mat6x6 kinematics = Mat6x6::Zero();
  kinematics(0, 1) = 1.0;
  kinematics(2, 4) = kinematics(3, 5) = 1.0;
  EXPECT_EQ(A.topRows<4>(), kinematics.topRows<4>());
  EXPECT_EQ(B.head<4>(), (Vec4() << 0.0, 1.0, 0.0, 0.0).finished());
}

// TDE-LQR's gain is the limit of the Riccati difference equation on its design model, iterated
// here from X = Q with nothing but products and a scalar division (a gain from
// `(R - G'XG)^-1` survived: no test compared the gain with anything but a stable loop).
TEST(TdeLqr, TdeLqrGainIsTheLimitOfTheRiccatiIteration) {
  const TdeLqrConfig c;
  const TdeLqr ctrl(c);
  for (int axis = 0; axis < 2; ++axis) {
    Mat7x7 Phi;
    Vec7 G;
    tde_lqr_axis_model(c.nominal, c.T, ctrl.lag_gain()[axis], Phi, G);
    Mat7x7 Q = Mat7x7::Zero(), X;
    Q.topLeftCorner<6, 6>() = tde_lqr_state_weights(c.Q, c.nominal);
    X = Q;
    Eigen::Matrix<double, 1, 7> K;
    for (int it = 0; it < 2'000'000; ++it) {
      const Vec7 XG = X * G;
      K = (XG.transpose() * Phi) / (c.R + G.dot(XG));
      const Mat7x7 next = Q + Phi.transpose() * X * (Phi - G * K);
      const double change = (next - X).cwiseAbs().maxCoeff() / next.cwiseAbs().maxCoeff();
      X = 0.5 * (next + next.transpose());
      if (change < 1e-15) break;
    }
    for (int j = 0; j < 7; ++j)
      EXPECT_NEAR(ctrl.gain()(axis, j), K[j], 1e-7 * K.cwiseAbs().maxCoeff()) << axis << " " << j;
  }
}

// The speed drive with the industrial sensors (quantised encoders, Kalman filter): without the
// drive's force report the filter has no input and its random-walk force cannot follow the
// drive, and TDE-LQR diverged at 2 s; with the report as the filter's input it runs through
// (docs/controllers.md, "Speed drives"). 4 s of Scenario 1's move.
TEST(TdeLqr, SpeedDriveWithIndustrialSensorsRunsOnTheDrivesForceReport) {
  for (const bool reported : {false, true}) {
    SimulationConfig cfg;
    cfg.reference.moves = {paper_move()};
    cfg.initial.q << 0, 0, 0.052, 0.052, 0.052, 0.052;
    cfg.disturbance = Disturbance::paper_harmonic();
    cfg.duration = 4.0;
    cfg.sensors = sensor_preset("industrial");
    cfg.actuator = actuator_preset("industrial_speed");
    cfg.estimator.kind = EstimatorKind::kKalman;
    if (!reported) {
      cfg.sensors.force_measured = Vec2::Zero();
      cfg.estimator.input = EstimatorInput::kNone;
    }
    TdeLqr lqr;
    SimulationLog log(cfg.num_samples(lqr.period()));
    const SimulationSummary sum = simulate(cfg, lqr, log.view());
    EXPECT_EQ(sum.status, reported ? SimulationStatus::kCompleted : SimulationStatus::kDiverged)
        << (reported ? "with" : "without") << " the report: " << sum.reason;
  }
}

// The position and speed weights are the payload's: a trolley offset that the swing cancels at the
// payload costs nothing beyond the swing, one that moves the payload costs Q[0] per m^2.
TEST(TdeLqr, PositionWeightsAreOnThePayload) {
  CraneParams p;
  p.l1 = 7.0;
  p.l2 = 1.5;
  const Vec6 Q = (Vec6() << 400.0, 40.0, 200.0, 300.0, 20.0, 30.0).finished();
  const Mat6x6 W = tde_lqr_state_weights(Q, p);
  Vec6 under;  // trolley 8.5 m ahead, both ropes at -1 rad: the payload on its reference
  under << p.l1 + p.l2, 0.0, -1.0, -1.0, 0.0, 0.0;
  EXPECT_NEAR(under.dot(W * under), Q[2] + Q[3], 1e-9);
  Vec6 moving;  // the same at speed: trolley 8.5 m/s, both ropes at -1 rad/s
  moving << 0.0, p.l1 + p.l2, 0.0, 0.0, -1.0, -1.0;
  EXPECT_NEAR(moving.dot(W * moving), Q[4] + Q[5], 1e-9);
  Vec6 off = Vec6::Zero();
  off[0] = 2.0;
  EXPECT_NEAR(off.dot(W * off), 4.0 * Q[0], 1e-9);
  EXPECT_TRUE(W.isApprox(W.transpose()));
}

// The reference state that puts the payload on the path: under an acceleration a the ropes lean
// at -a / g and the trolley leads by (l1 + l2) a / g; the jerk gives the rates; a planned swing is
// followed as it is.
TEST(TdeLqr, PayloadReferenceLeadsThePayloadByThePendulumsLean) {
  PayloadReference ref;
  ReferenceSample r;
  r.pos = Vec2(3.0, 1.0);
  r.vel = Vec2(0.5, 0.2);
  r.acc = Vec2(0.2, -0.1);
  const double T = 0.002, L = 9.0, g = 9.8;
  ref.advance(r, T);  // the first sample: no jerk yet
  Vec6 z = ref.state(r, 0, L, g);
  EXPECT_DOUBLE_EQ(z[0], 3.0 + L * 0.2 / g);
  EXPECT_DOUBLE_EQ(z[1], 0.5);
  EXPECT_DOUBLE_EQ(z[2], -0.2 / g);
  EXPECT_DOUBLE_EQ(z[3], -0.2 / g);
  EXPECT_DOUBLE_EQ(z[4], 0.0);
  r.acc[1] += 0.3 * T;  // a jerk of 0.3 m/s^3 on y
  ref.advance(r, T);
  z = ref.state(r, 1, L, g);
  EXPECT_NEAR(z[1], 0.2 + L * 0.3 / g, 1e-9);
  EXPECT_NEAR(z[4], -0.3 / g, 1e-9);
  EXPECT_NEAR(z[5], -0.3 / g, 1e-9);
  EXPECT_DOUBLE_EQ(ref.state(r, 0, L, g)[1], 0.5);  // x kept its acceleration
  r.swing_angle[1] = 0.01;  // y's hook: a planned swing
  z = ref.state(r, 1, L, g);
  EXPECT_DOUBLE_EQ(z[0], 1.0);
  EXPECT_DOUBLE_EQ(z[2], 0.01);
  EXPECT_DOUBLE_EQ(z[4], 0.0);
  ref.reset();
  ref.advance(r, T);
  EXPECT_DOUBLE_EQ(ref.state(r, 0, L, g)[1], 0.5);  // no jerk after a reset
}

}  // namespace
}  // namespace antisway
