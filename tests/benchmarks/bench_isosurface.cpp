// Isosurface extraction: Follicle's topologically correct extraction against VTK's
// vtkMarchingCubes and vtkFlyingEdges3D on the same 256³ field and isovalue, in one run; and
// Follicle on curvilinear hexahedra (triangles per second).
//   bench_isosurface --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "hair/iso/Isosurface.h"
#include "hair/iso/ScalarField.h"

#include "VolumeFiles.h"

#include "ProlateShell.h"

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

/// The tests' ventricle shell (tests/support/ProlateShell.h), @p nl elements through the wall,
/// 8× as many around and 4× along, with a strain-like field.
hair::HexMesh ventricle(int nl)
{
  return follicle::test::prolateShellHexMesh(nl,
    4 * nl,
    8 * nl,
    [](const follicle::test::ShellNode& n)
    {
      using namespace follicle::test;
      return 0.2 * (n.lambda - kShellLambdaMin) / (kShellLambdaMax - kShellLambdaMin) +
        0.05 * std::sin(3.0 * n.theta) * std::cos(4.0 * n.mu);
    });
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
