// The lab's measurements (issue 5): distortion report of the bunny under one mapping (floor
// 50 ms), statistics of 1,000,000 strands (floor 200 ms), LSCM on the seamed bunny (floor 2 s).
// Run: build/release/tests/benchmarks/bench_lab --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true   (quote the medians)
#include "hair/analysis/Statistics.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/MeshIO.h"
#include "hair/mapping/AutoUv.h"
#include "hair/mapping/Distortion.h"
#include "hair/mapping/Mapping.h"
#include "hair/style/Style.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/ParametricSurface.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

namespace
{
const hair::TriangleMesh& bunny()
{
  static const hair::TriangleMesh mesh =
    hair::prepareMesh(hair::readOff(std::string(FOLLICLE_MESH_DIR) + "/bunny00.off"));
  return mesh;
}

void BM_DistortionBunny(benchmark::State& state)
{
  const hair::TriangleMesh& mesh = bunny();
  hair::MappingParameters parameters;
  parameters.kind =
    state.range(0) == 0 ? hair::MappingKind::Cylindrical : hair::MappingKind::Spherical;
  const hair::ResolvedMapping mapping = hair::resolveMapping(parameters, mesh);
  for (auto _ : state)
  {
    const hair::DistortionReport report = hair::computeDistortion(mesh, mapping);
    benchmark::DoNotOptimize(report.overlappingFaces);
  }
  state.counters["faces"] = static_cast<double>(mesh.faces.size());
}
BENCHMARK(BM_DistortionBunny)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// A million strands of 16 nodes on the parametric sphere of radius 8 (grown once).
struct MillionStrands
{
  hair::SphereSurface sphere{ 8.0f };
  hair::Style style;
  std::unique_ptr<hair::HairGrower> grower;
  hair::Groom groom;

  MillionStrands()
  {
    style = hair::makeEmptyStyle(256);
    for (int y = 0; y < 256; ++y)
    {
      for (int x = 0; x < 256; ++x)
      {
        style.placement.image.at(x, y, 0) = 1.0f;
        style.placement.image.at(x, y, 1) = 0.5f;
      }
    }
    style.mapping.kind = hair::MappingKind::Parametric;
    // Per area: strands spread evenly over the sphere, as a real groom's are.
    style.growth.densityMode = hair::DensityMode::PerArea;
    style.growth.maxDensity = 1000000.0f / (4.0f * 3.14159265f * 64.0f);
    grower = std::make_unique<hair::HairGrower>(sphere, style);
    groom = grower->grow();
  }
};

void BM_StatisticsMillionStrands(benchmark::State& state)
{
  static const MillionStrands data;
  for (auto _ : state)
  {
    const hair::GroomStatistics s = hair::computeStatistics(data.groom, *data.grower);
    benchmark::DoNotOptimize(s.curvature.mean);
  }
  state.counters["strands"] = static_cast<double>(data.groom.strandCount());
}
BENCHMARK(BM_StatisticsMillionStrands)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LscmSeamedBunny(benchmark::State& state)
{
  const hair::TriangleMesh& mesh = bunny();
  for (auto _ : state)
  {
    hair::AutoUvReport report;
    const hair::TriangleMesh out = hair::computeAutoUvs(mesh, hair::AutoUvMethod::Lscm, &report);
    benchmark::DoNotOptimize(out.uvs.data());
    state.counters["solver_ms"] = report.milliseconds;
  }
}
BENCHMARK(BM_LscmSeamedBunny)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
} // namespace

BENCHMARK_MAIN();
