// Where `follicle-cli grow --mesh bunny00.off --style data/styles/bunny-fur/style.json
// --max-strands 100000` spends its time before and after growing, stage by stage (issue 12:
// the whole process within 0.5 s). Each stage runs alone on inputs made once; the sum is close to
// the CLI's "prepared ... in N ms" line plus the growth.
// Run: build/release/tests/benchmarks/bench_preparation --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true   (quote the medians, all stages in one run)
#include "MeshFiles.h"

#include "hair/growth/GrowthBudget.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/ImageIO.h"
#include "hair/io/MeshIO.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"
#include "hair/surface/DistanceField.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/SignedDistance.h"

#include <benchmark/benchmark.h>

#include <string>

namespace
{
const std::string kBunny = std::string(FOLLICLE_MESH_DIR) + "/bunny00.off";
const std::string kStyle = std::string(FOLLICLE_DATA_DIR) + "/styles/bunny-fur/style.json";

const hair::TriangleMesh& preparedBunny()
{
  static const hair::TriangleMesh mesh = hair::prepareMesh(hair::readOff(kBunny));
  return mesh;
}

const hair::Style& bunnyStyle()
{
  static const hair::Style style = hair::loadStyle(kStyle);
  return style;
}

/// libhair's own OFF reader, as vtkHairMeshReader calls it.
void BM_ReadOff(benchmark::State& state)
{
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(hair::readOff(kBunny));
  }
}
BENCHMARK(BM_ReadOff)->Unit(benchmark::kMillisecond);

/// What follicle-cli reads a mesh file with (the VTK reader, its output and back to a soup).
void BM_ReadMeshFile(benchmark::State& state)
{
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(follicle::readMeshFile(kBunny));
  }
}
BENCHMARK(BM_ReadMeshFile)->Unit(benchmark::kMillisecond);

void BM_PrepareMesh(benchmark::State& state)
{
  const hair::PolygonSoup soup = hair::readOff(kBunny);
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(hair::prepareMesh(soup));
  }
}
BENCHMARK(BM_PrepareMesh)->Unit(benchmark::kMillisecond);

/// The style file and its three PNG maps.
void BM_LoadStyle(benchmark::State& state)
{
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(hair::loadStyle(kStyle));
  }
}
BENCHMARK(BM_LoadStyle)->Unit(benchmark::kMillisecond);

// The parts of HairGrower's collision surface, one by one.
void BM_CapOpenBorders(benchmark::State& state)
{
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(hair::capOpenBorders(preparedBunny()));
  }
}
BENCHMARK(BM_CapOpenBorders)->Unit(benchmark::kMillisecond);

void BM_MeshSignedDistance(benchmark::State& state)
{
  const hair::CappedMesh capped = hair::capOpenBorders(preparedBunny());
  for (auto _ : state)
  {
    const hair::MeshSignedDistance distance(capped.mesh);
    benchmark::DoNotOptimize(&distance);
  }
}
BENCHMARK(BM_MeshSignedDistance)->Unit(benchmark::kMillisecond);

void BM_DistanceField(benchmark::State& state)
{
  const hair::CappedMesh capped = hair::capOpenBorders(preparedBunny());
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(hair::DistanceField::fromClosedMesh(capped.mesh));
  }
}
BENCHMARK(BM_DistanceField)->Unit(benchmark::kMillisecond);

/// The whole of SurfaceSource::makeGrower: mapping, face tables, collision surface.
void BM_HairGrower(benchmark::State& state)
{
  for (auto _ : state)
  {
    const hair::HairGrower grower(preparedBunny(), bunnyStyle());
    benchmark::DoNotOptimize(&grower);
  }
}
BENCHMARK(BM_HairGrower)->Unit(benchmark::kMillisecond);

/// The strand cap (expectedStrandCount over the maps).
void BM_GrowthBudget(benchmark::State& state)
{
  hair::Style style = bunnyStyle();
  const hair::HairGrower grower(preparedBunny(), style); // references style
  const float density = style.growth.maxDensity;
  for (auto _ : state)
  {
    style.growth.maxDensity = density;
    benchmark::DoNotOptimize(
      hair::checkGrowthBudget(grower, style, kStyle, false, false, 1ull << 34, 100000));
  }
}
BENCHMARK(BM_GrowthBudget)->Unit(benchmark::kMillisecond);

/// The growth of the capped style (100,084 strands), all threads.
void BM_Grow(benchmark::State& state)
{
  hair::Style style = bunnyStyle();
  const hair::HairGrower grower(preparedBunny(), style); // references style
  (void)hair::checkGrowthBudget(grower, style, kStyle, false, false, 1ull << 34, 100000);
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(grower.grow(0));
  }
}
BENCHMARK(BM_Grow)->Unit(benchmark::kMillisecond);
} // namespace

BENCHMARK_MAIN();
