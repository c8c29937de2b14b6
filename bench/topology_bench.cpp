/// \file topology_bench.cpp
/// topology() throughput (triangles/s) on a ≥ 5M-triangle annulus with holes generated in
/// process: a 1600 × 1600 quad grid glued into an annulus, one quad in every 40 × 40 block
/// removed (1600 holes). Two labellings: grid order (cache friendly, as a mesher writes
/// it) and vertices and faces randomly permuted (worst case for memory locality).

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <isopeel/verify/orientation.hpp>
#include <isopeel/verify/topology.hpp>

namespace {

using isopeel::verify::Triangle;
using isopeel::verify::TriangleComplex;
using isopeel::verify::VertexId;

constexpr int kSide = 1600;  // quads per side: 2·1600² − 2·1600 = 5,116,800 triangles
constexpr int kBlock = 40;   // one hole per 40 × 40 block

TriangleComplex annulus_with_holes() {
  const int m = kSide, n = kSide;
  auto id = [n](int i, int j) { return static_cast<VertexId>(i * n + (j % n)); };
  TriangleComplex k;
  k.vertex_count = static_cast<std::size_t>((m + 1) * n);
  k.triangles.reserve(static_cast<std::size_t>(2 * m * n));
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i % kBlock == kBlock / 2 && j % kBlock == kBlock / 2) continue;
      k.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      k.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return k;
}

TriangleComplex shuffled(TriangleComplex k) {
  std::mt19937 rng(5);
  std::vector<VertexId> label(k.vertex_count);
  for (std::size_t v = 0; v < label.size(); ++v) label[v] = static_cast<VertexId>(v);
  std::shuffle(label.begin(), label.end(), rng);
  for (Triangle& t : k.triangles) t = {label[t[0]], label[t[1]], label[t[2]]};
  std::shuffle(k.triangles.begin(), k.triangles.end(), rng);
  return k;
}

const TriangleComplex& mesh(bool shuffle) {
  static const TriangleComplex ordered = annulus_with_holes();
  static const TriangleComplex permuted = shuffled(ordered);
  return shuffle ? permuted : ordered;
}

void report_rate(benchmark::State& state, const TriangleComplex& k) {
  state.counters["triangles/s"] = benchmark::Counter(
      static_cast<double>(k.triangles.size()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(k.triangles.size());
}

void bm_topology(benchmark::State& state) {
  const TriangleComplex& k = mesh(state.range(0) != 0);
  long boundary_loops = 0;
  for (auto _ : state) {
    const auto r = isopeel::verify::topology(k);
    boundary_loops = r.boundary_loops;
    benchmark::DoNotOptimize(boundary_loops);
  }
  // 2 rows of the annulus + one loop per hole.
  if (boundary_loops != 2 + (kSide / kBlock) * (kSide / kBlock)) {
    static std::string message;  // SkipWithError keeps the pointer
    message = "boundary loops " + std::to_string(boundary_loops) + ", expected 1602";
    state.SkipWithError(message.c_str());
  }
  report_rate(state, k);
}
BENCHMARK(bm_topology)->ArgName("shuffled")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void bm_orient_consistently(benchmark::State& state) {
  const TriangleComplex& k = mesh(state.range(0) != 0);
  for (auto _ : state) {
    auto o = isopeel::verify::orient_consistently(k);
    benchmark::DoNotOptimize(o.flipped_faces);
  }
  report_rate(state, k);
}
BENCHMARK(bm_orient_consistently)
    ->ArgName("shuffled")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
