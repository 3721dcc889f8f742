#include <demfe/core/progress.h>

#include <iomanip>
#include <iostream>

namespace demfe::core
{
  ProgressReporter::ProgressReporter (const double end_time,
                                      const double interval_seconds)
      : end_time (end_time)
      , interval (interval_seconds)
      , next_report (interval_seconds)
  {
  }

  void
  ProgressReporter::update (const double time, const unsigned long step)
  {
    if ((++calls & 1023) != 0 || interval <= 0.)
      return;
    const double elapsed = timer.wall_time ();
    if (elapsed < next_report)
      return;
    next_report       = elapsed + interval;
    const double done = end_time > 0. ? time / end_time : 1.;
    // The caller's later output keeps its format: the flags and precision
    // are restored after the line.
    const std::ios_base::fmtflags flags     = std::cout.flags ();
    const std::streamsize         precision = std::cout.precision ();
    std::cout << "  t = " << std::setprecision (4) << time << " s ("
              << std::fixed << std::setprecision (1) << 100. * done
              << " %), step " << step << ", " << elapsed << " s elapsed";
    if (done > 0.)
      std::cout << ", about " << elapsed * (1. - done) / done << " s left";
    std::cout << std::endl;
    std::cout.flags (flags);
    std::cout.precision (precision);
  }

  double
  ProgressReporter::wall_time () const
  {
    return timer.wall_time ();
  }
} // namespace demfe::core
