#ifndef demfe_core_step_count_h
#define demfe_core_step_count_h

namespace demfe::core
{
  /// More steps than a run could take (days at 1e7 steps per second): an
  /// end time or a time step that needs them is a mistake.
  constexpr double max_steps = 1e12;

  /**
   * @brief The number of steps of @p time_step [s] that reach 'Time/End
   * time' = @p end_time [s], ceil(end_time / time_step) up to round-off. A
   * clear error names the end time and the step when it exceeds
   * max_steps or the step is not positive, before an integer count would
   * overflow (it wrapped to a few steps or none).
   */
  unsigned long
  step_count (double end_time, double time_step);
} // namespace demfe::core

#endif
