// The atlas on the whole Stanford bunny (issue 17: floor 5 s on 2 cores), with its parts:
// charting, flattening (CGAL's LSCM or ARAP per chart) and packing, as counters in ms.
// Run: build/release/tests/benchmarks/bench_atlas --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true   (quote the medians)
#include "hair/io/MeshIO.h"
#include "hair/mapping/Atlas.h"
#include "hair/style/Style.h"
#include "hair/surface/MeshPreparation.h"

#include <benchmark/benchmark.h>

#include <string>

namespace
{
const hair::TriangleMesh& bunny()
{
  static const hair::TriangleMesh mesh =
    hair::prepareMesh(hair::readOff(std::string(FOLLICLE_MESH_DIR) + "/bunny00.off"));
  return mesh;
}

/// Arg 0: flattening (0 LSCM, the default; 1 ARAP); arg 1: threads.
void BM_AtlasBunny(benchmark::State& state)
{
  const hair::TriangleMesh& mesh = bunny();
  hair::AtlasParameters parameters;
  parameters.flattening =
    state.range(0) == 0 ? hair::AtlasFlattening::Lscm : hair::AtlasFlattening::Arap;
  const int threads = static_cast<int>(state.range(1));
  hair::AtlasReport report;
  for (auto _ : state)
  {
    const hair::Atlas atlas = hair::computeAtlas(mesh, parameters, &report, threads);
    benchmark::DoNotOptimize(atlas.mesh.uvs.data());
  }
  state.counters["faces"] = static_cast<double>(mesh.faces.size());
  state.counters["charts"] = static_cast<double>(report.charts);
  state.counters["charting_ms"] = report.chartingMs;
  state.counters["flattening_ms"] = report.flatteningMs;
  state.counters["packing_ms"] = report.packingMs;
}
BENCHMARK(BM_AtlasBunny)
  ->Args({ 0, 2 })
  ->Args({ 1, 2 })
  ->Args({ 0, 1 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);
} // namespace

BENCHMARK_MAIN();
