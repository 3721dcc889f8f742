#ifndef demfe_core_progress_h
#define demfe_core_progress_h

#include <deal.II/base/timer.h>

namespace demfe::core
{
  /**
   * @brief One line of progress on stdout every @p interval seconds of wall
   * time (simulated time, share done, steps, elapsed and remaining wall time).
   * Runs shorter than the interval print nothing.
   */
  class ProgressReporter
  {
  public:
    ProgressReporter (const double end_time, const double interval_seconds);

    /// Cheap to call every step: reads the clock only every 1024 calls.
    void
    update (const double time, const unsigned long step);

    double
    wall_time () const;

  private:
    double        end_time;
    double        interval;
    double        next_report;
    unsigned long calls = 0;
    dealii::Timer timer;
  };
} // namespace demfe::core

#endif
