#pragma once
// What the simulator's whole-image pixel passes (renderer.cc, rgbd_noise.cc) share: the attribute
// that compiles a pass for AVX2 beside the baseline instruction set, and the split of an image's
// rows over threads.
//
// RIGIDCAL_PIXEL_PASS: with GCC on x86-64, target_clones("avx2", "default"): the loader picks the
// AVX2 version where the processor has it. Both run the same IEEE operations in the same order
// (the "avx2" target enables no FMA, and sim/CMakeLists.txt compiles these files with
// -ffp-contract=off), so they give the same bytes; the AVX2 one is about twice as fast
// (docs/performance.md); -DRIGIDCAL_PIXEL_PASS= builds the baseline alone. The files are also compiled with -fno-math-errno -fno-trapping-math so
// that sqrt, round and the selects of their loops vectorise; neither changes a result.

#include <algorithm>
#include <thread>
#include <vector>

#if !defined(RIGIDCAL_PIXEL_PASS) && defined(__GNUC__) && !defined(__clang__) && \
    defined(__x86_64__) && defined(__has_attribute)
#if __has_attribute(target_clones)
#define RIGIDCAL_PIXEL_PASS __attribute__((target_clones("avx2", "default")))
#endif
#endif
#ifndef RIGIDCAL_PIXEL_PASS
#define RIGIDCAL_PIXEL_PASS
#endif

namespace rigidcal::sim {

/// Runs band(first_row, end_row) over `rows` rows split into up to `threads` contiguous bands (of
/// at least 16 rows), the first one in the calling thread. `band` must not throw. A pass whose
/// result depends on the row alone gives the same bytes whatever `threads` is.
template <typename Band>
void ForEachBand(int rows, int threads, const Band& band) {
  threads = std::clamp(threads, 1, std::max(1, rows / 16));
  if (threads == 1) {
    band(0, rows);
    return;
  }
  auto edge = [rows, threads](int t) {
    return static_cast<int>(static_cast<long long>(rows) * t / threads);
  };
  std::vector<std::thread> workers;
  workers.reserve(static_cast<size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) {
    workers.emplace_back([&band, &edge, t] { band(edge(t), edge(t + 1)); });
  }
  band(0, edge(1));
  for (std::thread& worker : workers) worker.join();
}

}  // namespace rigidcal::sim
