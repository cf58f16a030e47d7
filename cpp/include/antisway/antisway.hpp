// Everything of the library in one include. Layers, lower ones never including higher ones:
//   core/     fixed-size types, configuration checks (Range, ConfigStatus, ConfigError), field tables
//   model/    crane parameters, dynamics, RK4, disturbances, noise, linear analysis
//   control/  the controller interface, the reference (online generator), TDE, the controllers
//   sim/      the closed-loop simulator
//   rt/       the fixed-rate host loop and the lock-free mailbox to it
//   detail/   internals (the fast math kernels), not part of the API
#pragma once

#include "antisway/version.hpp"

#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/fp_mode.hpp"
#include "antisway/core/types.hpp"

#include "antisway/model/analysis.hpp"
#include "antisway/model/disturbance.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/model/noise.hpp"
#include "antisway/model/params.hpp"

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/controller.hpp"
#include "antisway/control/input_shaper.hpp"
#include "antisway/control/lqr.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/control/reference.hpp"
#include "antisway/control/sample_guard.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde.hpp"
#include "antisway/control/tde_lqr.hpp"

#include "antisway/sim/simulation.hpp"

#include "antisway/rt/realtime_loop.hpp"
