// The memory hierarchy the packing benchmark runs on (doc/benchmarks.md,
// "What limits it"): the latency of a dependent load against the size of
// the data it wanders over, and the bandwidth of a streamed read and copy.
// A guest's share of a host's caches is not what lscpu reports, so each
// invocation measures it.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <random>
#include <vector>

namespace
{
  using Clock = std::chrono::steady_clock;

  double
  seconds_since (const Clock::time_point start)
  {
    return std::chrono::duration<double> (Clock::now () - start).count ();
  }

  // One cache line: the next line's index and padding.
  struct alignas (64) Line
  {
    std::size_t next;
    char        padding[64 - sizeof (std::size_t)];
  };

  /// Nanoseconds per load of a chase through @p bytes of lines, each
  /// linked to the next of a shuffled order (one cycle through all): each
  /// load waits for the one before, so neither the prefetchers nor the
  /// out-of-order core hide it.
  double
  load_latency (const std::size_t bytes, std::mt19937_64 &random)
  {
    const std::size_t        n = bytes / sizeof (Line);
    std::vector<std::size_t> order (n);
    std::iota (order.begin (), order.end (), std::size_t (0));
    std::shuffle (order.begin (), order.end (), random);
    std::vector<Line> lines (n);
    for (std::size_t k = 0; k < n; ++k)
      lines[order[k]].next = order[(k + 1) % n];
    std::size_t at = 0;
    for (std::size_t k = 0; k < n; ++k) // one round to warm the caches
      at = lines[at].next;
    constexpr std::size_t loads = 4'000'000;
    const auto            start = Clock::now ();
    for (std::size_t k = 0; k < loads; ++k)
      at = lines[at].next;
    const double elapsed = seconds_since (start);
    // The final index keeps the chase from being optimized away.
    if (at >= n)
      std::cerr << "unreachable\n";
    return elapsed / loads * 1e9;
  }

  struct Bandwidth
  {
    double read;
    double copy;
  };

  /// GB/s of summing and of copying arrays of @p bytes each, best of a few
  /// rounds.
  Bandwidth
  stream_bandwidth (const std::size_t bytes)
  {
    const std::size_t   n = bytes / sizeof (double);
    std::vector<double> a (n, 1.), b (n, 0.);
    double              best_read = 0., best_copy = 0., sink = 0.;
    for (int round = 0; round < 4; ++round)
    {
      auto start = Clock::now ();
      // Four sums: the adds do not wait for each other.
      double s0 = 0., s1 = 0., s2 = 0., s3 = 0.;
      for (std::size_t k = 0; k + 3 < n; k += 4)
      {
        s0 += a[k];
        s1 += a[k + 1];
        s2 += a[k + 2];
        s3 += a[k + 3];
      }
      sink += s0 + s1 + s2 + s3;
      best_read = std::max (best_read, bytes / seconds_since (start) / 1e9);
      start     = Clock::now ();
      std::copy (a.begin (), a.end (), b.begin ());
      best_copy =
        std::max (best_copy, 2. * bytes / seconds_since (start) / 1e9);
      sink += b[round];
    }
    if (sink < 0.)
      std::cerr << "unreachable\n";
    return {best_read, best_copy};
  }
} // namespace

int
main ()
{
  std::mt19937_64 random (2026);
  std::cout << std::fixed << std::setprecision (1) << "memory_latency_ns";
  for (const double megabytes : {0.25, 1., 2., 4., 8., 32., 128.})
    std::cout << ' ' << std::setprecision (megabytes < 1. ? 2 : 0) << megabytes
              << "MB=" << std::setprecision (1)
              << load_latency (static_cast<std::size_t> (megabytes * 1048576.),
                               random);
  const Bandwidth bandwidth = stream_bandwidth (std::size_t (128) << 20);
  std::cout << "\nmemory_stream_GBps 128MB read=" << bandwidth.read
            << " copy=" << bandwidth.copy << '\n';
  return 0;
}
