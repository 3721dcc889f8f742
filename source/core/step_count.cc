#include <deal.II/base/exceptions.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/core/step_count.h>

#include <algorithm>
#include <cmath>

namespace demfe::core
{
  unsigned long
  step_count (const double end_time, const double time_step)
  {
    const double n = std::ceil (end_time / time_step - 1e-9);
    AssertThrow (time_step > 0. && n <= max_steps,
                 dealii::ExcMessage (
                   "parameter 'Time/End time' = " + format_number (end_time) +
                   " s takes " + format_number (n) + " steps of " +
                   format_number (time_step) + " s; allowed: at most " +
                   format_number (max_steps) +
                   " steps (a shorter run or a larger time step)"));
    // At least one step: an end time below 1e-9 steps gave 0 steps, and
    // the FE loops an infinite step end / 0.
    return std::max (1ul, static_cast<unsigned long> (n));
  }
} // namespace demfe::core
