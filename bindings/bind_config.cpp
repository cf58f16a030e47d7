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
      m, {[] { return SlidingModeConfig{}; }, doc::SlidingModeConfig});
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
  bind_fields<State>(m, {[] { return State{}; }, doc::State});
  bind_fields<CraneParams>(m, {[] { return CraneParams{}; }, doc::CraneParams});
  bind_fields<FaultPolicy>(m, {[] { return FaultPolicy{}; }, doc::FaultPolicy});
  bind_fields<ActuatorLimit>(m, {[] { return ActuatorLimit{}; }, doc::ActuatorLimit});
  bind_fields<ReferenceLimits>(m, {[] { return ReferenceLimits{}; }, doc::ReferenceLimits});
  bind_fields<RealtimeLoopConfig>(m, {[] { return RealtimeLoopConfig{}; }, doc::RealtimeLoopConfig});

  bind_sliding_mode_config(m);

  bind_fields<TdeLqrConfig>(
      m, {[] { return TdeLqrConfig{}; }, doc::TdeLqrConfig});

  bind_fields<ShaperConfig>(m, {[] { return ShaperConfig{}; }, doc::ShaperConfig});
  bind_fields<ShapedPdConfig>(
      m, {[] { return ShapedPdConfig{}; }, doc::ShapedPdConfig});
}

}  // namespace antisway::bindings
