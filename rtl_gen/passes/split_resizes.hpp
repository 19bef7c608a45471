// Lowering before scheduling: a resize that rounds half up and then saturates is an adder and a
// comparator in series; where that is more logic than one stage holds (stage_budget_ns), it
// becomes two resizes, so that the scheduler can put a register between them: the rounded value
// in a format that holds every rounded value (the plan's `compared` width at the result's
// fraction bits: exact, it never wraps), then the saturation into the result's format. Bit for
// bit the same.
#pragma once

#include "rtl_gen/ir/ir.hpp"
#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/schedule/delay_model.hpp"

namespace mppi::rtl {

PassStats split_slow_resizes(Graph& g, double budget_ns, const DelayModel& model = {});

}  // namespace mppi::rtl
