// Isosurfaces of unstructured finite elements (issue 19): a linear hexahedral mesh of
// 1,000,000 cells, Follicle against vtkContourFilter on the same unstructured grid in one run;
// and triangles per second for quadratic, triquadratic and cubic Lagrange hexahedra and
// quadratic and cubic Lagrange tetrahedra (Follicle beside vtkContourFilter's linear
// subdivision). Extraction only: the meshes are built before timing.
//   bench_elements --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "hair/iso/ElementMesh.h"
#include "hair/iso/Isosurface.h"

#include "UnstructuredGrids.h"

#include "ElementBlocks.h"

#include <benchmark/benchmark.h>
#include <vtkContourFilter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <numbers>

namespace
{
constexpr float kIso = 0.2f;

/// Schwarz P, three periods over the block, plus a slow wave (as bench_isosurface's grid).
double schwarz(const glm::dvec3& p)
{
  const double w = 6.0 * std::numbers::pi;
  return std::cos(w * p.x) + std::cos(w * p.y) + std::cos(w * p.z) +
    0.3 * std::sin(2.0 * p.x + 3.0 * p.y);
}

/// A block of n³ elements of @p type over the unit cube, the field schwarz() at the nodes.
hair::ElementMesh block(hair::CellType type, int order, int n)
{
  const auto place = [n](const glm::dvec3& q) { return q / static_cast<double>(n); };
  return follicle::test::elementBlock(type,
    order,
    n,
    n,
    n,
    place,
    [&](const glm::dvec3& q, std::size_t) { return schwarz(place(q)); });
}

const hair::ElementMesh& linearMillion()
{
  static const hair::ElementMesh mesh = block(hair::CellType::Hexahedron, 1, 100);
  return mesh;
}

const vtkSmartPointer<vtkUnstructuredGrid>& linearMillionGrid()
{
  static const vtkSmartPointer<vtkUnstructuredGrid> grid =
    follicle::toUnstructuredGrid(linearMillion());
  return grid;
}

void count(benchmark::State& state, std::size_t cells, std::size_t triangles)
{
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles_per_s"] = benchmark::Counter(
    static_cast<double>(triangles), benchmark::Counter::kIsIterationInvariantRate);
}

std::size_t vtkContour(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkContourFilter> filter;
  filter->SetInputData(grid);
  filter->SetValue(0, kIso);
  filter->ComputeScalarsOff();
  filter->Update();
  return static_cast<std::size_t>(filter->GetOutput()->GetNumberOfPolys());
}

void BM_FollicleLinearHex1M(benchmark::State& state)
{
  const hair::ElementMesh& mesh = linearMillion();
  hair::IsosurfaceOptions options;
  options.threads = static_cast<int>(state.range(0));
  std::size_t triangles = 0;
  for (auto _ : state)
  {
    const hair::TriangleMesh surface = hair::extractIsosurface(mesh, kIso, options);
    triangles = surface.faces.size();
    benchmark::DoNotOptimize(surface.positions.data());
  }
  count(state, mesh.cellCount(), triangles);
}
BENCHMARK(BM_FollicleLinearHex1M)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VtkContourFilterLinearHex1M(benchmark::State& state)
{
  vtkUnstructuredGrid* grid = linearMillionGrid();
  std::size_t triangles = 0;
  for (auto _ : state)
  {
    triangles = vtkContour(grid);
  }
  count(state, static_cast<std::size_t>(grid->GetNumberOfCells()), triangles);
}
BENCHMARK(BM_VtkContourFilterLinearHex1M)->Unit(benchmark::kMillisecond)->UseRealTime();

struct HigherOrder
{
  hair::CellType type;
  int order;
  int n;
};
const HigherOrder kHigherOrder[] = {
  { hair::CellType::QuadraticHexahedron, 2, 16 },
  { hair::CellType::TriquadraticHexahedron, 2, 16 },
  { hair::CellType::LagrangeHexahedron, 3, 12 },
  { hair::CellType::QuadraticTetra, 2, 10 },
  { hair::CellType::LagrangeTetrahedron, 3, 8 },
};
const char* const kHigherOrderNames[] = { "quadratic_hex",
  "triquadratic_hex",
  "lagrange3_hex",
  "quadratic_tet",
  "lagrange3_tet" };

void BM_FollicleHigherOrder(benchmark::State& state)
{
  const HigherOrder& h = kHigherOrder[state.range(0)];
  state.SetLabel(kHigherOrderNames[state.range(0)]);
  const hair::ElementMesh mesh = block(h.type, h.order, h.n);
  hair::IsosurfaceOptions options;
  options.threads = 1;
  std::size_t triangles = 0;
  for (auto _ : state)
  {
    const hair::TriangleMesh surface = hair::extractIsosurface(mesh, kIso, options);
    triangles = surface.faces.size();
    benchmark::DoNotOptimize(surface.positions.data());
  }
  count(state, mesh.cellCount(), triangles);
}
BENCHMARK(BM_FollicleHigherOrder)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VtkContourFilterHigherOrder(benchmark::State& state)
{
  const HigherOrder& h = kHigherOrder[state.range(0)];
  state.SetLabel(kHigherOrderNames[state.range(0)]);
  const vtkSmartPointer<vtkUnstructuredGrid> grid =
    follicle::toUnstructuredGrid(block(h.type, h.order, h.n));
  std::size_t triangles = 0;
  for (auto _ : state)
  {
    triangles = vtkContour(grid);
  }
  count(state, static_cast<std::size_t>(grid->GetNumberOfCells()), triangles);
}
BENCHMARK(BM_VtkContourFilterHigherOrder)
  ->DenseRange(0, 4)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
} // namespace

BENCHMARK_MAIN();
