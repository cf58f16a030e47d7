// libFuzzer target for Controller::update(): the input bytes are read as a stream of samples
// (12 doubles for q, qd and one for the time step), fed to every controller. The contract under
// test: no crash, no sanitizer report, a finite force, zero force when a fault is latched.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"

namespace {

void check(const antisway::ControlOutput& out, antisway::ControlStatus st) {
  if (!out.force.allFinite()) std::abort();
  if (st != out.status) std::abort();
  if (st == antisway::ControlStatus::kFault && out.force != antisway::Vec2::Zero()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static antisway::AsmcTde asmc;
  static antisway::SmcSac model(antisway::SmcSacReading::kModel);
  static antisway::SmcSac plain(antisway::SmcSacReading::kPlain);
  static antisway::TdeLqr lqr;
  antisway::Controller* controllers[] = {&asmc, &model, &plain, &lqr};
  for (antisway::Controller* c : controllers) c->reset();

  // One sample: q (6), qd (6), a time step, and the reference's position, velocity and
  // acceleration (2 each): the reference is an input of every cycle, so it is fuzzed too.
  constexpr std::size_t kSample = 19 * sizeof(double);
  double t = 0.0;
  antisway::ControlOutput out;
  for (std::size_t off = 0; off + kSample <= size; off += kSample) {
    double v[19];
    std::memcpy(v, data + off, kSample);
    antisway::Measurement m;
    for (int i = 0; i < 6; ++i) {
      m.q[i] = v[i];
      m.qd[i] = v[6 + i];
    }
    // Mostly forward time with the fuzzer free to send anything, including NaN or going back.
    t = std::isfinite(v[12]) && std::abs(v[12]) < 1.0 ? t + 0.002 + v[12] : v[12];
    antisway::ReferenceSample r;
    for (int i = 0; i < 2; ++i) {
      r.pos[i] = v[13 + i];
      r.vel[i] = v[15 + i];
      r.acc[i] = v[17 + i];
    }
    for (antisway::Controller* c : controllers) check(out, c->update(m, r, t, out));
  }
  return 0;
}
