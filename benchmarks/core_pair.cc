// Whether the guest's two vCPUs run on two cores of the host at the moment
// or on the two hardware threads of one (doc/benchmarks_log.md, "Thread
// speed-up from runs seconds apart, and the core probe"): a
// loop that keeps a core's floating-point units busy, timed on one thread
// and on two at once. Two cores run the pair in the time of one loop (a
// speed-up near 2); two hardware threads of one core share its units (near
// 1). The guest's topology (lscpu) does not tell which the host gave it,
// and the host may move the vCPUs while the bench runs. It also times a
// cache line handed back and forth between the two threads: longer when
// the two cores share no cache (another chiplet or socket), which is what
// a chunk's rows cost when they change thread.

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <thread>

namespace
{
  using Clock = std::chrono::steady_clock;

  /// Independent chains x -> 0.999999 x + 1e-6 (the values stay near its
  /// fixed point 1), as many as a core needs to fill its multiply-add
  /// units from one thread: 32 doubles in eight 256-bit registers (built
  /// for this machine, -march=native; 256 bits, since two cores busy with
  /// 512-bit work may clock lower), each a multiply-add of four cycles'
  /// latency on two units.
  double
  busy_loop (const long rounds)
  {
    std::array<double, 32> x;
    for (std::size_t k = 0; k < x.size (); ++k)
      x[k] = 1. + 1e-3 * static_cast<double> (k);
    for (long r = 0; r < rounds; ++r)
      for (double &v : x)
        v = 0.999999 * v + 1e-6;
    double sum = 0.;
    for (const double v : x)
      sum += v;
    return sum;
  }

  /// Wall seconds of @p threads loops of @p rounds, run at once, the best
  /// of three tries.
  double
  seconds_of (const unsigned int threads, const long rounds)
  {
    double best = 1e300;
    for (int attempt = 0; attempt < 3; ++attempt)
    {
      // The sums keep the loops from being optimized away.
      std::array<double, 2> sums{};
      const auto            start = Clock::now ();
      if (threads == 1)
        sums[0] = busy_loop (rounds);
      else
      {
        std::thread other ([&sums, rounds] { sums[1] = busy_loop (rounds); });
        sums[0] = busy_loop (rounds);
        other.join ();
      }
      best = std::min (
        best, std::chrono::duration<double> (Clock::now () - start).count ());
      if (sums[0] + sums[1] < 0.)
        std::cerr << "unreachable\n";
    }
    return best;
  }

  /// Nanoseconds for one hand-over of a cache line between two threads:
  /// each waits for the other's count and writes the next, so every write
  /// moves the line to the other core. The best of three tries.
  double
  line_transfer_ns ()
  {
    constexpr long hand_overs = 200'000;
    double         best       = 1e300;
    for (int attempt = 0; attempt < 3; ++attempt)
    {
      alignas (64) std::atomic<long> count{0};
      const auto                     pass = [&count] (const long parity)
      {
        for (long k = parity; k < hand_overs; k += 2)
        {
          while (count.load (std::memory_order_acquire) != k)
          {
          }
          count.store (k + 1, std::memory_order_release);
        }
      };
      const auto  start = Clock::now ();
      std::thread other (pass, 1);
      pass (0);
      other.join ();
      best = std::min (
        best, std::chrono::duration<double> (Clock::now () - start).count ());
    }
    return best / hand_overs * 1e9;
  }
} // namespace

int
main ()
{
  // About 0.1 s of one loop on a core of a few GHz.
  constexpr long rounds   = 100'000'000;
  const double   one      = seconds_of (1, rounds);
  const double   two      = seconds_of (2, rounds);
  const double   transfer = line_transfer_ns ();
  std::cout << std::fixed << std::setprecision (2)
            << "core_pair compute_speedup=" << 2. * one / two
            << std::setprecision (0) << " line_transfer_ns=" << transfer
            << '\n';
  return 0;
}
