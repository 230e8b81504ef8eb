// Isosurface extraction: Follicle's topologically correct extraction against VTK's
// vtkMarchingCubes and vtkFlyingEdges3D on the same 256³ field and isovalue, in one run; and
// Follicle on curvilinear hexahedra (triangles per second).
//   bench_isosurface --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "hair/Isosurface.h"
#include "hair/ScalarField.h"

#include "vtkHairVolumeReader.h"

#include <benchmark/benchmark.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkMarchingCubes.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cmath>
#include <numbers>

namespace
{
constexpr float kIso = 0.2f;

/// Schwarz P surface, three periods along each axis, plus a slow wave: a large, curved surface
/// with saddles everywhere.
const hair::RegularGrid& grid256()
{
  static const hair::RegularGrid grid = []
  {
    hair::RegularGrid g;
    const int n = 256;
    g.dims = { n, n, n };
    g.spacing = glm::dvec3(1.0 / (n - 1));
    g.values.resize(static_cast<std::size_t>(n) * n * n);
    const double w = 6.0 * std::numbers::pi;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
          const glm::dvec3 p = g.point(i, j, k);
          g.values[g.index(i, j, k)] = static_cast<float>(std::cos(w * p.x) + std::cos(w * p.y) +
            std::cos(w * p.z) + 0.3 * std::sin(2.0 * p.x + 3.0 * p.y));
        }
    return g;
  }();
  return grid;
}

void BM_Follicle(benchmark::State& state)
{
  const hair::RegularGrid& grid = grid256();
  hair::IsosurfaceOptions options;
  options.threads = static_cast<int>(state.range(0));
  std::size_t triangles = 0;
  for (auto _ : state)
  {
    const hair::TriangleMesh mesh = hair::extractIsosurface(grid, kIso, options);
    triangles = mesh.faces.size();
    benchmark::DoNotOptimize(mesh.positions.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles_per_s"] = benchmark::Counter(
    static_cast<double>(triangles), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Follicle)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

template<class Filter>
void runVtk(benchmark::State& state)
{
  const vtkSmartPointer<vtkImageData> image = follicle::toImageData(grid256());
  std::size_t triangles = 0;
  for (auto _ : state)
  {
    vtkNew<Filter> filter;
    filter->SetInputData(image);
    filter->SetValue(0, kIso);
    filter->ComputeNormalsOn(); // Follicle's surface has normals from the gradient too
    filter->ComputeScalarsOff();
    filter->Update();
    triangles = static_cast<std::size_t>(filter->GetOutput()->GetNumberOfPolys());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles_per_s"] = benchmark::Counter(
    static_cast<double>(triangles), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_VtkMarchingCubes(benchmark::State& state)
{
  runVtk<vtkMarchingCubes>(state);
}
BENCHMARK(BM_VtkMarchingCubes)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VtkFlyingEdges3D(benchmark::State& state)
{
  runVtk<vtkFlyingEdges3D>(state);
}
BENCHMARK(BM_VtkFlyingEdges3D)->Unit(benchmark::kMillisecond)->UseRealTime();

/// A left-ventricle-like shell of curved hexahedra (prolate spheroidal), state.range(0) elements
/// through the wall, 8× as many around and 4× along, with a strain-like field.
hair::HexMesh ventricle(int nl)
{
  const int nm = 4 * nl;
  const int nt = 8 * nl;
  hair::HexMesh mesh;
  const auto id = [&](int i, int j, int k)
  { return static_cast<std::uint32_t>(i + (nl + 1) * (j + (nm + 1) * (k % nt))); };
  for (int k = 0; k < nt; ++k)
    for (int j = 0; j <= nm; ++j)
      for (int i = 0; i <= nl; ++i)
      {
        const double l = 0.6 + 0.4 * i / nl;
        const double m = 0.25 + (0.65 * std::numbers::pi - 0.25) * j / nm;
        const double t = 2.0 * std::numbers::pi * k / nt;
        mesh.nodes.emplace_back(std::sinh(l) * std::sin(m) * std::cos(t),
          std::sinh(l) * std::sin(m) * std::sin(t),
          std::cosh(l) * std::cos(m));
        mesh.values.push_back(
          static_cast<float>(0.2 * (l - 0.6) / 0.4 + 0.05 * std::sin(3.0 * t) * std::cos(4.0 * m)));
      }
  for (int k = 0; k < nt; ++k)
    for (int j = 0; j < nm; ++j)
      for (int i = 0; i < nl; ++i)
        mesh.elements.push_back({ id(i, j, k),
          id(i + 1, j, k),
          id(i + 1, j + 1, k),
          id(i, j + 1, k),
          id(i, j, k + 1),
          id(i + 1, j, k + 1),
          id(i + 1, j + 1, k + 1),
          id(i, j + 1, k + 1) });
  return mesh;
}

void BM_FollicleCurvilinear(benchmark::State& state)
{
  const hair::HexMesh mesh = ventricle(static_cast<int>(state.range(0)));
  std::size_t triangles = 0;
  for (auto _ : state)
  {
    // Several nested surfaces through the wall.
    triangles = 0;
    for (const float iso : { 0.05f, 0.1f, 0.15f })
    {
      triangles += hair::extractIsosurface(mesh, iso).faces.size();
    }
  }
  state.counters["elements"] = static_cast<double>(mesh.elements.size());
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles_per_s"] = benchmark::Counter(
    static_cast<double>(triangles), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FollicleCurvilinear)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();
} // namespace

BENCHMARK_MAIN();
