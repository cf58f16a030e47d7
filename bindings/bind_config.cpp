// The configurations with a field table, bound by the generic binder (fields.hpp): the plant's
// state, the crane's parameters, the fault policy and actuator limit, the controllers'
// configurations (with those three nested: antisway/config_tree.hpp), the reference limits and
// the real-time loop's configuration. SimulationConfig
// and Move are bound with the simulator (bind_simulation.cpp).
#include <pybind11/pybind11.h>

#include "antisway/control/controller.hpp"
#include "antisway/control/input_shaper.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/params.hpp"
#include "antisway/rt/realtime_loop.hpp"
#include "antisway_docstrings.hpp"
#include "fields.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

// SlidingModeConfig with its two sets of published gains, asmc_tde_defaults() and
// smc_sac_defaults().
void bind_sliding_mode_config(py::module_& m) {
  auto smc = bind_fields<SlidingModeConfig>(
      m, {[] { return SlidingModeConfig{}; },
          "Used by AsmcTde and SmcSac; smc_sac_defaults() gives the baseline's gains."});
  const auto smc_binding = std::make_shared<Binding<SlidingModeConfig>>();
  smc.def_static("asmc_tde_defaults", [smc_binding](const py::kwargs& kw) {
    return with_fields(*smc_binding, asmc_tde_defaults(), kw);
  }, doc::asmc_tde_defaults)
      .def_static("smc_sac_defaults", [smc_binding](const py::kwargs& kw) {
        return with_fields(*smc_binding, smc_sac_defaults(), kw);
      }, doc::smc_sac_defaults);
}
}  // namespace

void bind_configs(py::module_& m) {
  bind_fields<State>(m, {[] { return State{}; },
                         "The initial state of a run (SimulationConfig.initial); the simulator checks its\n"
                         "positions and angles against the run's limits."});
  bind_fields<CraneParams>(m, {[] { return CraneParams{}; },
                               "Defaults are Table 1 of the paper plus the friction and damping values it "
                               "omits\n(docs/model.md, \"Assumed values\")."});
  bind_fields<FaultPolicy>(m, {[] { return FaultPolicy{}; },
                               "An invalid sample (non-finite, out of these bounds, time not increasing, a "
                               "non-finite\nreference or law output) is bridged by holding the last valid force "
                               "for up to\nmax_hold_samples samples; one more and the controller commands zero "
                               "force and latches\na fault until reset()."});
  bind_fields<ActuatorLimit>(m, {[] { return ActuatorLimit{}; },
                                 "inf (the default, as in the paper) disables the limit of that axis."});
  bind_fields<ReferenceLimits>(m, {[] { return ReferenceLimits{}; },
                                   "inf means unlimited. A move whose duration is derived needs a finite velocity "
                                   "or\nacceleration limit; a jog needs finite acceleration and jerk limits."});
  bind_fields<RealtimeLoopConfig>(m, {[] { return RealtimeLoopConfig{}; },
                                      "The configuration of the fixed-rate host loop (rt/realtime_loop.hpp)."});

  bind_sliding_mode_config(m);

  bind_fields<TdeLqrConfig>(
      m, {[] { return TdeLqrConfig{}; },
          "The TDE inner loop of ASMC-TDE with an LQR outer loop on the tracking error and the swing\n"
          "(docs/controllers.md, \"TDE-LQR\")."});

  bind_fields<ShaperConfig>(m, {[] { return ShaperConfig{}; },
                                "Designed on the two swing modes of the nominal double pendulum at construction\n"
                                "(docs/input_shaping.md)."});
  bind_fields<ShapedPdConfig>(
      m, {[] { return ShapedPdConfig{}; },
          "The industrial baseline: the shaped reference tracked by a PID trolley loop with friction and\n"
          "inertia feed-forward (docs/input_shaping.md)."});
}

}  // namespace antisway::bindings
