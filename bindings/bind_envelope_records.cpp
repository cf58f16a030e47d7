// The envelope's configuration records, SimulationConfig.envelope and its zones (docs/operator.md): bound
// before SimulationConfig, whose child they are.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "antisway/control/envelope.hpp"
#include "antisway_docstrings.hpp"
#include "fields.hpp"

namespace py = pybind11;

namespace antisway::bindings {

void bind_envelope_records(py::module_& m) {
  bind_fields<EnvelopeZone>(m, {[] { return EnvelopeZone{}; }, doc::EnvelopeZone});
  bind_fields<EnvelopeConfig>(m, {[] { return EnvelopeConfig{}; }, doc::EnvelopeConfig});
}

}  // namespace antisway::bindings
