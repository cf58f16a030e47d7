// One template binds every built-in controller: the constructor from its configuration (the
// arguments are also its read-only properties and its pickle state), update(), copy, deepcopy
// and pickle. reset(), period and name are bound once, on Controller (bind_control.cpp).
#pragma once

#include <pybind11/pybind11.h>

#include <array>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "antisway/control/controller.hpp"
#include "convert.hpp"
#include "fields.hpp"

namespace antisway::bindings {

namespace py = pybind11;

// update() for Python: measurements are checked for shape only, never for finiteness, so the
// controller's own fault policy can be exercised from Python. A Python subclass's exception
// (recorded by its trampoline) is raised here. `where` names the arguments in a message.
ControlOutput py_update(Controller& ctrl, const py::object& q, const py::object& qd, const py::object& reference,
                        const py::object& t, const std::string& where, const py::object& applied_force);

// update() of cls, named `where` in a message (see py_update).
template <class Cls>
Cls& def_update(Cls& cls, const std::string& where, const std::string& doc) {
  using py_convert::Arg;
  return cls.def("update", [where](typename Cls::type& c, const Arg<py_convert::DoubleArray>& q,
                                   const Arg<py_convert::DoubleArray>& qd, const Arg<ReferenceSample>& r,
                                   const Arg<double>& t, const py::object& applied_force) {
    return py_update(c, q.obj, qd.obj, r.obj, t.obj, where, applied_force);
  }, py::arg("q"), py::arg("qd"), py::arg("reference"), py::arg("t"), py::arg("applied_force") = py::none(), doc.c_str());
}

// The docstring of update(), with what s, e and f_hat hold for this controller.
std::string update_doc(const char* s_meaning, const char* e_meaning, const char* f_hat_meaning);

// What s, e and f_hat hold in the sliding-mode laws (update_doc's arguments).
inline constexpr const char* kSurface = "the sliding surface s = ed + Gamma e (eq. 8) [m/s].";
inline constexpr const char* kCombined = "the combined error e = q_a - q_r - q_lu (eq. 7) [m].";
inline constexpr const char* kTdeEstimate =
    "the lumped-term estimate f_hat = F(t - T) - M_const qdd_a(t - T) (eq. 12) [N].";

// What sets one controller apart: its Python name and docs, its constructor arguments (also its
// read-only properties and its pickle state) and what a pickle would lose of a controller that
// has run. `doc` is the summary and the law; the Parameters and Raises sections are generated
// from the arguments: a configuration by its field table's doc and `arg_docs` (its default),
// any other argument by its `arg_docs` entry alone; `refused` says when ConfigError is raised.
template <class C, class... A>
struct ControllerSpec {
  const char* name;
  const char* doc;
  std::array<const char*, sizeof...(A)> args;
  std::array<const char*, sizeof...(A)> arg_docs;
  const char* refused;
  std::tuple<A...> defaults;
  std::tuple<A...> (*state)(const C&);
  std::string update_doc;
  const char* run_state = "its TDE history and fault state";
};

// One argument's entry of the Parameters section and its clause of the ValueError entry.
template <class A>
std::pair<std::string, std::string> argument_doc(const char* name, const char* arg_doc) {
  if constexpr (std::is_class_v<A>) {
    const FieldTable<A>& t = fields<A>();
    return {std::string(name) + " : " + t.owner + ", optional\n" +
                wrapped(capitalised(t.doc) + " Default: " + arg_doc + ".", "    "),
            std::string(name) + " is not a " + t.owner};
  } else {
    return {arg_doc, std::string(name) + " is not one of its values"};
  }
}

template <class C, class... A, std::size_t... I>
std::string controller_doc(const ControllerSpec<C, A...>& s, std::index_sequence<I...>) {
  const std::pair<std::string, std::string> entries[] = {argument_doc<A>(s.args[I], s.arg_docs[I])...};
  std::string params, clauses;
  for (const auto& [entry, clause] : entries) {
    params += entry;
    clauses += (clauses.empty() ? "" : ", or ") + clause;
  }
  return std::string(s.doc) + "\n\nParameters\n----------\n" + params + "\nRaises\n------\nValueError\n" +
         wrapped("If " + clauses + ".", "    ") + "ConfigError\n" + wrapped("If " + std::string(s.refused) + ".", "    ");
}

template <class C, class = void>
struct HasPristine : std::false_type {};
template <class C>
struct HasPristine<C, std::void_t<decltype(std::declval<const C&>().pristine())>> : std::true_type {};

// A pickle carries the constructor arguments only; the state of a controller that has run is
// refused rather than dropped. copy.deepcopy copies the full state.
template <class C>
void refuse_pickle_if_used(const C& c, const std::string& cls, const char* run_state) {
  if constexpr (HasPristine<C>::value)
    if (!c.pristine())
      throw py::type_error(cls + ": cannot pickle a controller that has run (" + run_state +
                           " are not picklable); call reset() first, or copy.deepcopy() it in this process");
}

template <class C, class... A, std::size_t... I>
py::class_<C, Controller> bind_controller(py::module_& m, const ControllerSpec<C, A...>& s, std::index_sequence<I...>) {
  using py_convert::Arg;
  using py_convert::FromPy;
  const std::string owner = s.name;
  const auto args = s.args;
  const auto make = [owner, args](const auto&... obj) { return C{FromPy<A>::get(obj, owner + "." + args[I])...}; };
  std::string names;
  for (const char* a : args) names += (names.empty() ? "" : ", ") + std::string(a);
  const std::string shape = "(" + names + (sizeof...(A) == 1 ? ",)" : ")");
  const std::string doc = controller_doc(s, std::index_sequence<I...>{});
  py::class_<C, Controller> cls(m, s.name, doc.c_str());
  cls.def(py::init([make](const Arg<A>&... a) { return make(a.obj...); }), py::arg_v(args[I], std::get<I>(s.defaults))...);
  (cls.def_property_readonly(args[I], [state = s.state](const C& c) { return std::get<I>(state(c)); },
                             ("The " + std::string(args[I]) + " it was built with.").c_str()), ...);
  const std::string copy_doc = std::string("A copy with the full state (") + s.run_state + ").";
  def_update(cls, owner + ".update", s.update_doc)
      .def("__copy__", [](const C& c) { return C(c); }, copy_doc.c_str())
      .def("__deepcopy__", [](const C& c, const py::dict&) { return C(c); }, py::arg("memo"), copy_doc.c_str())
      .def(py::pickle(
          [owner, state = s.state, lost = s.run_state](const C& c) {
            refuse_pickle_if_used(c, owner, lost);
            return py::tuple(py::cast(state(c)));
          },
          [owner, shape, make](const py::tuple& t) {
            if (t.size() != sizeof...(A)) throw py::value_error(owner + ": pickle state must be " + shape);
            return make(t[I]...);
          }));
  return cls;
}

template <class C, class... A>
py::class_<C, Controller> bind_controller(py::module_& m, const ControllerSpec<C, A...>& s) {
  return bind_controller(m, s, std::index_sequence_for<A...>{});
}

}  // namespace antisway::bindings
