// The Riccati solvers and the discrete design model of TDE-LQR, exposed so that tests can check
// them against an independent implementation (scipy.linalg) on the real models.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include "antisway/control/lqr.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/core/config.hpp"
#include "antisway_docstrings.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {

namespace {

constexpr const char* kPeriodScaleTail = R"doc(.

At T the TDE's nominal inertia is M_const (T / 2 ms) sqrt(s(T)) and the four swing weights of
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

}  // namespace

void bind_lqr(py::module_& m) {
  using py_convert::def_checked;
  using Mat = Eigen::MatrixXd;
  def_checked(m, "solve_care", +[](const Mat& A, const Mat& B, const Mat& Q, const Mat& R) { return solve_care(A, B, Q, R); },
        doc::solve_care, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"));
  def_checked(m, "solve_dare", +[](const Mat& A, const Mat& B, const Mat& Q, const Mat& R) { return solve_dare(A, B, Q, R); },
        doc::solve_dare, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"));
  def_checked(m, "care_residual", +[](const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& X) {
    return care_residual(A, B, Q, R, X);
  }, doc::care_residual, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"), py::arg("X"));
  def_checked(m, "dare_residual", +[](const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& X) {
    return dare_residual(A, B, Q, R, X);
  }, doc::dare_residual, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"), py::arg("X"));
  def_checked(m, "zero_order_hold", +[](const Mat& A, const Mat& B, double T) {
    Mat Ad, Bd;
    zero_order_hold(A, B, T, Ad, Bd);
    return py::make_tuple(Ad, Bd);
  }, doc::zero_order_hold, py::arg("A"), py::arg("B"), py::arg("T"));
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
  }, doc::tde_lqr_axis_model, py::arg("params"), py::arg("T"), py::arg("gamma"));
}

}  // namespace antisway::bindings
