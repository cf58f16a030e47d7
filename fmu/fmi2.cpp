// The FMI 2.0 Co-Simulation entry points, generic over a Model (compiled once per FMU with
// ANTISWAY_FMU_MODEL naming its model function). Every call checks its handle, its state and
// its value references, logs what is wrong through the importer's logger naming the variable,
// and returns fmi2Error; no exception leaves this file.
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>
#include <vector>

#include "fmi2Functions.h"
#include "model.hpp"

#ifndef ANTISWAY_FMU_MODEL
#error "define ANTISWAY_FMU_MODEL as the model function (controller_model or crane_model)"
#endif

namespace {

using antisway::fmu::Causality;
using antisway::fmu::Model;
using antisway::fmu::Variable;
using antisway::fmu::VarType;

const Model& model() { return antisway::fmu::ANTISWAY_FMU_MODEL(); }

enum class Phase { kInstantiated, kInitialization, kStepping, kTerminated, kError };

struct Component {
  std::string name;
  fmi2CallbackFunctions callbacks{};
  bool logging = false;
  Phase phase = Phase::kInstantiated;
  double time = 0.0;
  std::vector<double> values;
  std::unique_ptr<antisway::fmu::Instance> instance;

  void log(fmi2Status status, const char* fmt, ...) const {
    if (callbacks.logger == nullptr) return;
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    // The message is passed as the format with every '%' doubled: importers that format it
    // (printf-style) and those that take it as it is (FMPy's Python callbacks) both show it.
    std::string text;
    for (const char* p = buf; *p; ++p) text += (*p == '%') ? std::string("%%") : std::string(1, *p);
    callbacks.logger(callbacks.componentEnvironment, name.c_str(), status,
                     status == fmi2Error ? "logStatusError" : "logAll", text.c_str());
  }
  fmi2Status error(const char* fmt, const std::string& a, const std::string& b = "") {
    log(fmi2Error, fmt, a.c_str(), b.c_str());
    return fmi2Error;
  }
};

void start_values(Component& c) {
  const Model& m = model();
  c.values.resize(m.variables.size());
  for (std::size_t i = 0; i < m.variables.size(); ++i) c.values[i] = m.variables[i].start;
}

const char* type_name(VarType t) {
  return t == VarType::kReal ? "Real" : t == VarType::kInteger ? "Integer" : "Boolean";
}

// Checks the handle and the arrays of a get or set call.
Component* checked(fmi2Component comp, const fmi2ValueReference* vr, size_t n, const void* values) {
  auto* c = static_cast<Component*>(comp);
  if (c == nullptr) return nullptr;
  if (n > 0 && (vr == nullptr || values == nullptr)) {
    c->log(fmi2Error, "%s", "a value reference or value array is NULL");
    return nullptr;
  }
  return c;
}

template <class T>
fmi2Status get_values(fmi2Component comp, const fmi2ValueReference vr[], size_t n, T out[], VarType type) {
  Component* c = checked(comp, vr, n, out);
  if (c == nullptr) return fmi2Error;
  const Model& m = model();
  for (size_t i = 0; i < n; ++i) {
    const long row = row_of(m, vr[i]);
    if (row < 0) return c->error("value reference %s does not exist", std::to_string(vr[i]));
    const Variable& v = m.variables[static_cast<size_t>(row)];
    if (v.type != type) return c->error("%s is not of this type (it is %s)", v.name, type_name(v.type));
    out[i] = static_cast<T>(c->values[static_cast<size_t>(row)]);
  }
  return fmi2OK;
}

template <class T>
fmi2Status set_values(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const T in[], VarType type) {
  Component* c = checked(comp, vr, n, in);
  if (c == nullptr) return fmi2Error;
  if (c->phase == Phase::kTerminated || c->phase == Phase::kError)
    return c->error("%s: no value can be set after terminate or an error (call fmi2Reset)%s", c->name);
  const Model& m = model();
  for (size_t i = 0; i < n; ++i) {
    const long row = row_of(m, vr[i]);
    if (row < 0) return c->error("value reference %s does not exist", std::to_string(vr[i]));
    const Variable& v = m.variables[static_cast<size_t>(row)];
    if (v.type != type) return c->error("%s is not of this type (it is %s)", v.name, type_name(v.type));
    if (v.causality == Causality::kOutput) return c->error("%s is an output and cannot be set%s", v.name);
    const double value = static_cast<double>(in[i]);
    if (v.causality == Causality::kParameter) {
      if (c->phase == Phase::kStepping)
        return c->error("%s is a fixed parameter: set it before fmi2ExitInitializationMode%s", v.name);
      const bool whole = v.type == VarType::kReal || value == std::floor(value);
      if (!v.range.contains(value) || !whole) {
        c->log(fmi2Error, "%s must be %s (got %s)", v.name.c_str(), v.rule.c_str(),
               antisway::format_value(value).c_str());
        return fmi2Error;
      }
    }
    c->values[static_cast<size_t>(row)] = value;
  }
  return fmi2OK;
}

fmi2Status not_supported(fmi2Component comp, const char* what) {
  if (auto* c = static_cast<Component*>(comp)) c->log(fmi2Error, "%s is not supported by this FMU", what);
  return fmi2Error;
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String /*fmuResourceLocation*/, const fmi2CallbackFunctions* functions,
                              fmi2Boolean /*visible*/, fmi2Boolean loggingOn) {
  try {
    auto c = std::make_unique<Component>();
    c->name = instanceName ? instanceName : "";
    if (functions) c->callbacks = *functions;
    c->logging = loggingOn == fmi2True;
    if (fmuType != fmi2CoSimulation) {
      c->log(fmi2Error, "%s", "this FMU supports Co-Simulation only");
      return nullptr;
    }
    if (fmuGUID == nullptr || model().guid() != fmuGUID) {
      c->log(fmi2Error, "guid %s does not match this binary's %s (modelDescription.xml of another build)",
             fmuGUID ? fmuGUID : "(null)", model().guid().c_str());
      return nullptr;
    }
    start_values(*c);
    c->instance = model().make();
    return c.release();
  } catch (...) {
    return nullptr;
  }
}

void fmi2FreeInstance(fmi2Component c) { delete static_cast<Component*>(c); }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean loggingOn, size_t, const fmi2String[]) {
  auto* c = static_cast<Component*>(comp);
  if (c == nullptr) return fmi2Error;
  c->logging = loggingOn == fmi2True;
  return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean, fmi2Real, fmi2Real startTime, fmi2Boolean, fmi2Real) {
  auto* c = static_cast<Component*>(comp);
  if (c == nullptr) return fmi2Error;
  if (c->phase != Phase::kInstantiated) return c->error("%s: fmi2SetupExperiment must come right after fmi2Instantiate%s", c->name);
  if (!std::isfinite(startTime)) return c->error("%s: startTime must be finite%s", c->name);
  c->time = startTime;
  return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp) {
  auto* c = static_cast<Component*>(comp);
  if (c == nullptr) return fmi2Error;
  if (c->phase != Phase::kInstantiated) return c->error("%s: fmi2EnterInitializationMode called twice or too late%s", c->name);
  c->phase = Phase::kInitialization;
  return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp) {
  auto* c = static_cast<Component*>(comp);
  if (c == nullptr) return fmi2Error;
  if (c->phase != Phase::kInitialization) return c->error("%s: fmi2ExitInitializationMode without fmi2EnterInitializationMode%s", c->name);
  try {
    const std::string e = c->instance->initialize(c->values, c->time);
    if (!e.empty()) {
      c->phase = Phase::kError;
      c->log(fmi2Error, "%s", e.c_str());
      return fmi2Error;
    }
  } catch (const std::exception& ex) {
    c->phase = Phase::kError;
    c->log(fmi2Error, "%s", ex.what());
    return fmi2Error;
  }
  c->phase = Phase::kStepping;
  return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp) {
  auto* c = static_cast<Component*>(comp);
  if (c == nullptr) return fmi2Error;
  c->phase = Phase::kTerminated;
  return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp) {
  auto* c = static_cast<Component*>(comp);
  if (c == nullptr) return fmi2Error;
  try {
    start_values(*c);
    c->instance = model().make();
  } catch (...) {
    return fmi2Error;
  }
  c->phase = Phase::kInstantiated;
  c->time = 0.0;
  return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
  return get_values(c, vr, n, value, VarType::kReal);
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
  return get_values(c, vr, n, value, VarType::kInteger);
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
  return get_values(c, vr, n, value, VarType::kBoolean);
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], size_t n, fmi2String[]) {
  return n == 0 ? fmi2OK : not_supported(c, "fmi2GetString (the FMU has no String variable)");
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
  return set_values(c, vr, n, value, VarType::kReal);
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[]) {
  return set_values(c, vr, n, value, VarType::kInteger);
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]) {
  return set_values(c, vr, n, value, VarType::kBoolean);
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], size_t n, const fmi2String[]) {
  return n == 0 ? fmi2OK : not_supported(c, "fmi2SetString (the FMU has no String variable)");
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean) {
  auto* c = static_cast<Component*>(comp);
  if (c == nullptr) return fmi2Error;
  if (c->phase != Phase::kStepping)
    return c->error("%s: fmi2DoStep before fmi2ExitInitializationMode (or after terminate or an error)%s", c->name);
  if (!(h > 0.0) || !std::isfinite(h) || !std::isfinite(t))
    return c->error("%s: communicationStepSize must be > 0 and finite and the time finite (got h = %s)", c->name,
                    antisway::format_value(h));
  std::string warning;
  std::string e;
  try {
    e = c->instance->do_step(c->values, t, h, warning);
  } catch (const std::exception& ex) {  // out of memory
    e = ex.what();
  }
  if (!e.empty()) {
    c->phase = Phase::kError;
    c->log(fmi2Error, "%s", e.c_str());
    return fmi2Error;
  }
  c->time = t + h;
  if (!warning.empty()) {
    c->log(fmi2Warning, "%s", warning.c_str());
    return fmi2Warning;
  }
  return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) { return not_supported(c, "fmi2CancelStep"); }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) { return not_supported(c, "fmi2GetStatus"); }
fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind kind, fmi2Real* value) {
  auto* c = static_cast<Component*>(comp);
  if (c == nullptr || value == nullptr) return fmi2Error;
  if (kind != fmi2LastSuccessfulTime) return not_supported(comp, "this status kind");
  *value = c->time;
  return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) { return not_supported(c, "fmi2GetIntegerStatus"); }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind, fmi2Boolean*) { return not_supported(c, "fmi2GetBooleanStatus"); }
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) { return not_supported(c, "fmi2GetStringStatus"); }

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], const fmi2Real[]) {
  return not_supported(c, "fmi2SetRealInputDerivatives");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], fmi2Real[]) {
  return not_supported(c, "fmi2GetRealOutputDerivatives");
}
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate*) { return not_supported(c, "fmi2GetFMUstate"); }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate) { return not_supported(c, "fmi2SetFMUstate"); }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate*) { return not_supported(c, "fmi2FreeFMUstate"); }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t*) { return not_supported(c, "fmi2SerializedFMUstateSize"); }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], size_t) { return not_supported(c, "fmi2SerializeFMUstate"); }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte[], size_t, fmi2FMUstate*) { return not_supported(c, "fmi2DeSerializeFMUstate"); }
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2ValueReference[], size_t,
                                        const fmi2Real[], fmi2Real[]) {
  return not_supported(c, "fmi2GetDirectionalDerivative");
}

}  // extern "C"
