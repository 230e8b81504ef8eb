// Growth benchmarks: full regrow at 100k and 1M strands, regrow of a 16×16-texel block, each with
// surface collision on (the default) and off in the same run; the collision surface's build and
// memory; a full regrow with the curl map (curl and frizz), and with curl, frizz and the clump
// map together, against the same groom without them; the workloads of issue 21 (pores per texel
// 1 to 100, short and long strands, on a coarse and a fine mesh) beside the store limit, what
// writing their nodes alone costs.
// Run: build/release/tests/benchmarks/bench_growth --benchmark_repetitions=10
//      --benchmark_report_aggregates_only=true   (quote the medians; the CPU column is the
//      whole process's, all threads, which a loaded machine distorts less than the wall time)
#include "hair/core/Parallel.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/MeshIO.h"
#include "hair/style/Style.h"
#include "hair/surface/CollisionSurface.h"
#include "hair/surface/MeshPreparation.h"

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace
{
double meshArea(const hair::TriangleMesh& mesh)
{
  double area = 0.0;
  for (const auto& f : mesh.faces)
  {
    const glm::vec3 a = mesh.positions[f[0]];
    area += 0.5 * glm::length(glm::cross(mesh.positions[f[1]] - a, mesh.positions[f[2]] - a));
  }
  return area;
}

/// A style that grows about @p strands strands on @p mesh: image-driven density and length,
/// comb, cantilever bend and collision with the fitted ellipsoid (all of the work a real
/// groom does).
hair::Style benchmarkStyle(const hair::TriangleMesh& mesh,
  double strands,
  bool collision = true,
  bool curl = false,
  bool clump = false)
{
  hair::Style style;
  const int size = 256;
  style.placement.image = hair::Image(size, size, 3, 0.0f);
  style.colour.image = hair::Image(size, size, 3, 0.3f);
  style.comb.image = hair::Image(size, size, 3, 0.0f, hair::PixelEncoding::Float);
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      style.placement.image.at(x, y, 0) = 0.5f + 0.5f * std::sin(0.1f * static_cast<float>(x + y));
      style.placement.image.at(x, y, 1) = 0.5f + 0.25f * std::cos(0.07f * static_cast<float>(x));
      style.comb.image.at(x, y, 1) = -0.3f;
      style.comb.image.at(x, y, 0) = 0.2f * std::sin(0.05f * static_cast<float>(y));
    }
  }
  style.growth.segments = 15; // 16 nodes
  style.growth.maxLength = 2.0f;
  style.growth.gravity = 1.0f;
  style.growth.stiffness = 4.0f;
  style.volume.kind = hair::VolumeKind::Fitted;
  style.volume.fitScale = 0.85f;
  style.collision.enabled = collision;
  if (curl)
  {
    // Curl and frizz varying over the map: a few turns per strand, frizz a tenth of the radius.
    style.growth.maxCurlRadius = 0.05f * style.growth.maxLength;
    style.growth.maxCurlFrequency = 4.0f / style.growth.maxLength;
    style.growth.maxFrizz = 0.005f * style.growth.maxLength;
    style.curlMap.image = hair::Image(size, size, 3, 0.0f);
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        style.curlMap.image.at(x, y, 0) = 0.6f + 0.4f * std::sin(0.03f * static_cast<float>(x));
        style.curlMap.image.at(x, y, 1) = 0.6f + 0.4f * std::cos(0.05f * static_cast<float>(y));
        style.curlMap.image.at(x, y, 2) = 1.0f;
      }
    }
  }
  if (clump)
  {
    // Clumps of a few hundred strands, strength varying over the map.
    style.growth.maxClumpRadius = 0.018f * static_cast<float>(std::sqrt(meshArea(mesh)));
    style.clumpMap.image = hair::Image(size, size, 3, 0.0f);
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        style.clumpMap.image.at(x, y, 0) = 0.5f + 0.4f * std::sin(0.04f * static_cast<float>(x));
        style.clumpMap.image.at(x, y, 1) = 1.0f;
      }
    }
  }
  style.growth.maxDensity = 1.0f;
  const hair::HairGrower probe(mesh, style);
  style.growth.maxDensity = static_cast<float>(strands / probe.expectedStrandCount());
  return style;
}

const hair::TriangleMesh& mesh(const std::string& name)
{
  static std::map<std::string, hair::TriangleMesh> cache;
  auto it = cache.find(name);
  if (it == cache.end())
  {
    const hair::PolygonSoup soup = hair::readOff(std::string(FOLLICLE_MESH_DIR) + "/" + name);
    it = cache.emplace(name, hair::prepareMesh(soup)).first;
  }
  return it->second;
}

void fullGrow(benchmark::State& state, const std::string& meshName, double strands)
{
  const hair::TriangleMesh& m = mesh(meshName);
  const hair::Style style = benchmarkStyle(m, strands);
  const hair::HairGrower grower(m, style);
  const int threads = static_cast<int>(state.range(0));
  std::size_t grown = 0;
  std::size_t bytes = 0;
  for (auto _ : state)
  {
    hair::Groom groom = grower.grow(threads);
    grown = groom.strandCount();
    bytes = groom.memoryBytes();
    benchmark::DoNotOptimize(groom);
  }
  state.counters["strands"] = static_cast<double>(grown);
  state.counters["bytes_per_strand"] = static_cast<double>(bytes) / static_cast<double>(grown);
  state.counters["strands_per_s"] =
    benchmark::Counter(static_cast<double>(grown), benchmark::Counter::kIsIterationInvariantRate);
}

/// Times full regrows of @p grower's groom (memory reused) on range(0) threads; returns the groom.
hair::Groom timeFullRegrows(benchmark::State& state, const hair::HairGrower& grower)
{
  const int threads = static_cast<int>(state.range(0));
  hair::Groom groom = grower.grow(threads);
  for (auto _ : state)
  {
    grower.regrowAll(groom, threads);
    benchmark::DoNotOptimize(groom);
  }
  return groom;
}

/// A full regrow of an existing groom (memory reused), as after a global change in a session.
void fullRegrow(benchmark::State& state,
  const std::string& meshName,
  double strands,
  bool collision = true,
  bool curl = false,
  bool clump = false)
{
  const hair::TriangleMesh& m = mesh(meshName);
  const hair::Style style = benchmarkStyle(m, strands, collision, curl, clump);
  const hair::HairGrower grower(m, style);
  const hair::Groom groom = timeFullRegrows(state, grower);
  state.counters["strands"] = static_cast<double>(groom.strandCount());
  state.counters["strands_per_s"] = benchmark::Counter(
    static_cast<double>(groom.strandCount()), benchmark::Counter::kIsIterationInvariantRate);
}

/**
 * Issue 20: a new pose each iteration (the head turned to and fro about its neck, every vertex
 * moved), then a full regrow on it: with @p collisionSurface, setPose's own collision surface of
 * the pose (the frame's distance field, built each frame), else the grow alone (collision off).
 */
void poseRegrow(benchmark::State& state, const std::string& meshName, bool collision)
{
  const hair::TriangleMesh& m = mesh(meshName);
  const hair::Style style = benchmarkStyle(m, 100000, collision);
  hair::HairGrower grower(m, style);
  const int threads = static_cast<int>(state.range(0));
  hair::Groom groom = grower.grow(threads);
  std::vector<glm::vec3> pose(m.positions.size());
  int frame = 0;
  for (auto _ : state)
  {
    const float angle = 0.2f * std::sin(0.7f * static_cast<float>(++frame));
    const float c = std::cos(angle);
    const float s = std::sin(angle);
    for (std::size_t v = 0; v < pose.size(); ++v)
    {
      const glm::vec3& p = m.positions[v];
      pose[v] = glm::vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
    }
    grower.setPose(pose);
    grower.regrowAll(groom, threads);
    benchmark::DoNotOptimize(groom);
  }
  state.counters["strands"] = static_cast<double>(groom.strandCount());
}

/// The collision surface of a prepared mesh: its distance field and face grid, from scratch.
void buildCollisionSurface(benchmark::State& state, const std::string& meshName)
{
  const hair::TriangleMesh& m = mesh(meshName);
  std::size_t bytes = 0;
  for (auto _ : state)
  {
    const auto surface = hair::CollisionSurface::fromMesh(m);
    bytes = surface->memoryBytes();
    benchmark::DoNotOptimize(surface);
  }
  state.counters["MiB"] = static_cast<double>(bytes) / (1024.0 * 1024.0);
}

/**
 * Issue 21's workloads: uniform fur of about 100,000 strands × 16 nodes with @p poresPerTexel
 * pores a texel (the map's size set to give that count) and strands @p length long (the
 * benchmark style's are 2: long), surface and fitted-volume collision on; a full regrow.
 */
void workloadRegrow(benchmark::State& state,
  const std::string& meshName,
  float poresPerTexel,
  float length)
{
  const hair::TriangleMesh& m = mesh(meshName);
  hair::Style style;
  const auto styleOfSize = [&](int size)
  {
    style.placement.image = hair::Image(size, size, 3, 1.0f);
    style.colour.image = hair::Image(size, size, 3, 0.3f);
    style.comb.image = hair::Image(size, size, 3, 0.0f, hair::PixelEncoding::Float);
    style.growth.segments = 15;
    style.growth.maxLength = length;
    style.growth.gravity = 1.0f;
    style.growth.stiffness = 4.0f;
    style.growth.maxDensity = poresPerTexel;
    style.volume.kind = hair::VolumeKind::Fitted;
    style.volume.fitScale = 0.85f;
  };
  // Texels covered (at one pore each) scale with the map's area: a first guess, then the size
  // that gives about 100,000 strands.
  styleOfSize(256);
  const double atFirst = hair::HairGrower(m, style).expectedStrandCount();
  const int size = std::max(
    4, static_cast<int>(std::lround(256.0 * std::sqrt(100000.0 / std::max(atFirst, 1.0)))));
  styleOfSize(size);
  const hair::HairGrower grower(m, style);
  const hair::Groom groom = timeFullRegrows(state, grower);
  const auto strands = static_cast<double>(groom.strandCount());
  state.counters["strands"] = strands;
  state.counters["map"] = static_cast<double>(size);
  state.counters["ns_per_strand"] = benchmark::Counter(
    strands * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/**
 * The store limit the roofline measures growth against: writing range(1) strands × 16 nodes
 * (19.2 MB of float3 a 100,000) into memory already touched, on range(0) threads, in 256
 * tile-sized pieces: 100,000 stay in this machine's last-level cache, as a regrow's nodes do;
 * 1,000,000 go to memory.
 */
void storeLimit(benchmark::State& state)
{
  const auto kStrands = static_cast<std::size_t>(state.range(1));
  constexpr std::size_t kPieces = 256;
  const int threads = static_cast<int>(state.range(0));
  std::vector<std::vector<glm::vec3>> pieces(
    kPieces, std::vector<glm::vec3>(kStrands * 16 / kPieces));
  float value = 0.0f;
  for (auto _ : state)
  {
    value += 1.0f;
    hair::parallelFor(kPieces,
      threads,
      [&](std::size_t i) { std::fill(pieces[i].begin(), pieces[i].end(), glm::vec3(value)); });
    benchmark::DoNotOptimize(pieces.data());
    benchmark::ClobberMemory();
  }
  state.counters["GB_per_s"] = benchmark::Counter(
    static_cast<double>(kStrands * 16 * 12), benchmark::Counter::kIsIterationInvariantRate);
}

void regrowBlock(benchmark::State& state, const std::string& meshName)
{
  const hair::TriangleMesh& m = mesh(meshName);
  const hair::Style style = benchmarkStyle(m, 100000);
  const hair::HairGrower grower(m, style);
  hair::Groom groom = grower.grow();
  // A 16×16 block not aligned with the tiles (the worst case: it touches four tiles).
  int i = 0;
  std::size_t regrown = 0;
  for (auto _ : state)
  {
    const int x = 120 + 8 * (i % 4);
    const int y = 100 + 8 * (i++ % 3);
    const auto tiles =
      grower.regrow(groom, { x, y, x + 16, y + 16 }, static_cast<int>(state.range(0)));
    regrown = 0;
    for (const std::size_t t : tiles)
    {
      regrown += groom.tile(t).strandCount();
    }
  }
  state.counters["strands_regrown"] = static_cast<double>(regrown);
}

void registerAll()
{
  for (const std::string name : { "bunny00.off", "head.off" })
  {
    benchmark::RegisterBenchmark(
      ("FullGrow100k/" + name).c_str(), [name](benchmark::State& s) { fullGrow(s, name, 100000); })
      ->Arg(1)
      ->Arg(2)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
    benchmark::RegisterBenchmark(("FullRegrow100k/" + name).c_str(),
      [name](benchmark::State& s) { fullRegrow(s, name, 100000); })
      ->Arg(1)
      ->Arg(2)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
    benchmark::RegisterBenchmark(("FullRegrow100kNoSurfaceCollision/" + name).c_str(),
      [name](benchmark::State& s) { fullRegrow(s, name, 100000, false); })
      ->Arg(1)
      ->Arg(2)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
    // Issue 15: the same groom curled (curl and frizz from the curl map), in the same run.
    benchmark::RegisterBenchmark(("FullRegrow100kCurl/" + name).c_str(),
      [name](benchmark::State& s) { fullRegrow(s, name, 100000, true, true); })
      ->Arg(1)
      ->Arg(2)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
    // And with curl, frizz and clumps together: the floor is ≤ 1.5× FullRegrow100k.
    benchmark::RegisterBenchmark(("FullRegrow100kCurlClumpFrizz/" + name).c_str(),
      [name](benchmark::State& s) { fullRegrow(s, name, 100000, true, true, true); })
      ->Arg(1)
      ->Arg(2)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
    // Issue 20: a frame of a moving surface, pose and regrow, collision on (its field built for
    // the pose) and off; the floor is ≤ 33 ms with collision, beside FullRegrow100k.
    benchmark::RegisterBenchmark(("PoseRegrow100k/" + name).c_str(),
      [name](benchmark::State& s) { poseRegrow(s, name, true); })
      ->Arg(2)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
    benchmark::RegisterBenchmark(("PoseRegrow100kNoSurfaceCollision/" + name).c_str(),
      [name](benchmark::State& s) { poseRegrow(s, name, false); })
      ->Arg(2)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
    benchmark::RegisterBenchmark(("CollisionSurfaceBuild/" + name).c_str(),
      [name](benchmark::State& s) { buildCollisionSurface(s, name); })
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
    benchmark::RegisterBenchmark(
      ("Regrow16x16/" + name).c_str(), [name](benchmark::State& s) { regrowBlock(s, name); })
      ->Arg(1)
      ->Arg(2)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  }
  for (const std::string name : { "bunny00.off", "head.off" })
  {
    for (const float pores : { 1.0f, 10.0f, 100.0f })
    {
      for (const float length : { 0.25f, 2.0f })
      {
        const std::string id = name + "/pores_" + std::to_string(static_cast<int>(pores)) +
          "/length_" + (length < 1.0f ? "short" : "long");
        benchmark::RegisterBenchmark(("Workload100k/" + id).c_str(),
          [name, pores, length](benchmark::State& s) { workloadRegrow(s, name, pores, length); })
          ->Arg(2)
          ->Unit(benchmark::kMillisecond)
          ->MeasureProcessCPUTime()
          ->UseRealTime();
      }
    }
  }
  benchmark::RegisterBenchmark("StoreLimit", storeLimit)
    ->Args({ 1, 100000 })
    ->Args({ 2, 100000 })
    ->Args({ 2, 1000000 })
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
  for (const double strands : { 250000.0, 500000.0, 1000000.0 })
  {
    benchmark::RegisterBenchmark(
      ("FullGrowScaling/bunny00.off/" + std::to_string(static_cast<int>(strands))).c_str(),
      [strands](benchmark::State& s) { fullRegrow(s, "bunny00.off", strands); })
      ->Arg(2)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
  }
}
} // namespace

int main(int argc, char** argv)
{
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
