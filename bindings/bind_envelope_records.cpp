// The envelope's configuration records, SimulationConfig.envelope and its zones (docs/operator.md): bound
// before SimulationConfig, whose child they are.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "antisway/control/envelope.hpp"
#include "fields.hpp"

namespace py = pybind11;

namespace antisway::bindings {

void bind_envelope_records(py::module_& m) {
  bind_fields<EnvelopeZone>(m, {[] { return EnvelopeZone{}; },
                                "A no-go zone: x in [a, b], y in [c, d] and everything below z_top (z up, the\n"
                                "trolley rail at 0); the payload stays above it with the envelope's margin."});
  bind_fields<EnvelopeConfig>(m, {[] { return EnvelopeConfig{}; },
                                  "Travel limits of the trolley, the rope range and up to 16 no-go zones. The default\n"
                                  "is not in use; with a zone or a narrower range the run's moves go through the\n"
                                  "envelope planner (docs/operator.md)."});
}

}  // namespace antisway::bindings
