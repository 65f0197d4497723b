// Image comparison (harness/compare): the per-pixel pass rule's metrics and
// FLIP, in pixels a second, on images that differ everywhere by small
// amounts (the case of a render against its reference), and, with a shift
// radius, by more than the threshold, where every pixel runs the shift test.
// Both run rows on several threads (harness/core/parallel_for.h), so the
// rates are per second of wall-clock time (UseRealTime), not of the main
// thread's CPU time.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "harness/compare/flip.h"
#include "harness/compare/image_compare.h"

namespace {

using gooch::ImageF;

// A smooth gradient, and the same with a deterministic per-pixel offset
// of up to +-amplitude (an LCG: the same images on every run).
std::pair<ImageF, ImageF> image_pair(int size, float amplitude) {
  ImageF a(size, size), b(size, size);
  std::uint32_t state = 12345u;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      for (int c = 0; c < 4; ++c) {
        const float v = c == 3 ? 1.0f : float(x + y * c) / float(2 * size * 3);
        state = state * 1664525u + 1013904223u;
        const float noise = (float(state >> 8) / float(1u << 24) - 0.5f) * 2.0f * amplitude;
        a.at(x, y, c) = v;
        b.at(x, y, c) = c == 3 ? 1.0f : v + noise;
      }
    }
  }
  return {a, b};
}

void BM_CompareImages(benchmark::State& state) {
  const int size = int(state.range(0));
  const int shift = int(state.range(1));
  // Without a shift radius differences stay under the threshold (the usual
  // passing case); with one they exceed it, so every pixel is shift-tested.
  const auto [a, b] = image_pair(size, shift ? 0.05f : 0.004f);
  gooch::compare::Tolerance t;
  t.shift_radius = shift;
  for (auto _ : state) benchmark::DoNotOptimize(gooch::compare::compare_images(a, b, t));
  state.SetItemsProcessed(state.iterations() * std::int64_t(size) * size);
  state.SetLabel("pixels");
}
BENCHMARK(BM_CompareImages)->Args({512, 0})->Args({2048, 0})->Args({512, 1})->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_Flip(benchmark::State& state) {
  const int size = int(state.range(0));
  const auto [a, b] = image_pair(size, 0.02f);
  for (auto _ : state) benchmark::DoNotOptimize(gooch::compare::flip_error_map(a, b));
  state.SetItemsProcessed(state.iterations() * std::int64_t(size) * size);
  state.SetLabel("pixels");
}
BENCHMARK(BM_Flip)->Arg(1024)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
