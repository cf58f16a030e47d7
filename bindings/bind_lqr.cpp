// The Riccati solvers and the discrete design model of TDE-LQR, exposed so that tests can check
// them against an independent implementation (scipy.linalg) on the real models.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include "antisway/control/lqr.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/core/config.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {

namespace {

constexpr const char* kMatrixArgsDoc = R"doc(
Parameters
----------
A : numpy.ndarray
    State matrix, shape (n, n).
B : numpy.ndarray
    Input matrix, shape (n, m).
Q : numpy.ndarray
    State weight, shape (n, n), symmetric positive semi-definite.
R : numpy.ndarray
    Input weight, shape (m, m), symmetric positive definite.
)doc";
constexpr const char* kZeroOrderHoldDoc = R"doc(Zero-order-hold discretisation of xdot = A x + B u.

Parameters
----------
A : numpy.ndarray
    State matrix, shape (n, n).
B : numpy.ndarray
    Input matrix, shape (n, m).
T : float
    Sample period [s], > 0.

Returns
-------
tuple of numpy.ndarray
    (Ad, Bd) with x_{k+1} = Ad x_k + Bd u_k.

Raises
------
ValueError
    If the shapes disagree or T is not positive.
)doc";
constexpr const char* kPeriodScaleTail = R"doc(.

At T the TDE's nominal inertia is M_const (T / 2 ms) s(T) and the four swing weights of
TdeLqrConfig.Q are multiplied by s(T); at 1-2 ms s is exactly 1 (docs/beyond.md, "Across
control periods").

Parameters
----------
T : float
    Control period [s].

Returns
-------
float
    s(T), at least 1.
)doc";
constexpr const char* kTdeLqrAxisModelDoc = R"doc(The discrete 7-state design model of one TDE-LQR axis.

x_{k+1} = Phi x_k + G v_k for x = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload, w]:
pendulum_axis_model sampled with a zero-order hold at T, augmented with the inner loop's lag
a_k = (1 - gamma) a_{k-1} + gamma v_k. It uses the x-plane damping d_1, d_3.

Parameters
----------
params : CraneParams
    The (nominal) crane.
T : float
    Sample period [s].
gamma : float
    Lag gain of the TDE inner loop, M / m_axis.

Returns
-------
tuple of numpy.ndarray
    (Phi, G), shapes (7, 7) and (7, 1).

Raises
------
ValueError
    If params is not a CraneParams or T is not positive.
)doc";

}  // namespace

void bind_lqr(py::module_& m) {
  using py_convert::def_checked;
  using Mat = Eigen::MatrixXd;
  def_checked(m, "solve_care", +[](const Mat& A, const Mat& B, const Mat& Q, const Mat& R) { return solve_care(A, B, Q, R); },
        (std::string("Stabilising solution X of A'X + XA - X B R^-1 B'X + Q = 0 (Hamiltonian eigenvectors).\n") +
         kMatrixArgsDoc + "\nReturns\n-------\nnumpy.ndarray\n    X, shape (n, n).\n\nRaises\n------\nValueError\n"
                 "    If the shapes disagree or no stabilising solution exists.\n").c_str(),
              py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"));
  def_checked(m, "solve_dare", +[](const Mat& A, const Mat& B, const Mat& Q, const Mat& R) { return solve_dare(A, B, Q, R); },
        (std::string("Stabilising solution X of X = A'XA - A'XB (R + B'XB)^-1 B'XA + Q (doubling algorithm).\n") +
         kMatrixArgsDoc + "\nReturns\n-------\nnumpy.ndarray\n    X, shape (n, n).\n\nRaises\n------\nValueError\n"
                 "    If the shapes disagree or the doubling does not converge.\n").c_str(),
              py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"));
  def_checked(m, "care_residual", +[](const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& X) {
    return care_residual(A, B, Q, R, X);
  }, (std::string("Relative residual of a CARE solution: ||res||_F over the sum of its terms' norms.\n") + kMatrixArgsDoc +
         "X : numpy.ndarray\n    The solution, shape (n, n).\n\nReturns\n-------\nfloat\n    The relative residual.\n")
            .c_str(),
              py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"), py::arg("X"));
  def_checked(m, "dare_residual", +[](const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& X) {
    return dare_residual(A, B, Q, R, X);
  }, (std::string("Relative residual of a DARE solution: ||res||_F over the sum of its terms' norms.\n") + kMatrixArgsDoc +
         "X : numpy.ndarray\n    The solution, shape (n, n).\n\nReturns\n-------\nfloat\n    The relative residual.\n")
            .c_str(),
              py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"), py::arg("X"));
  def_checked(m, "zero_order_hold", +[](const Mat& A, const Mat& B, double T) {
    Mat Ad, Bd;
    zero_order_hold(A, B, T, Ad, Bd);
    return py::make_tuple(Ad, Bd);
  }, kZeroOrderHoldDoc, py::arg("A"), py::arg("B"), py::arg("T"));
  // The exponent is written into the docstring from its constant, not restated.
  static const std::string period_scale_doc =
      "TDE-LQR's stiffening at period T: s(T) = max(1, T / 2 ms)^" + format_value(kTdeLqrStiffeningExponent) +
      kPeriodScaleTail;
  def_checked(m, "tde_lqr_period_scale", +[](double T) { return tde_lqr_period_scale(T); }, period_scale_doc.c_str(),
              py::arg("T"));
  def_checked(m, "tde_lqr_axis_model", +[](const CraneParams& p, double T, double gamma) {
    Mat7x7 Phi;
    Vec7 G;
    tde_lqr_axis_model(p, T, gamma, Phi, G);
    return py::make_tuple(Mat(Phi), Mat(G));
  }, kTdeLqrAxisModelDoc, py::arg("params"), py::arg("T"), py::arg("gamma"));
}

}  // namespace antisway::bindings
