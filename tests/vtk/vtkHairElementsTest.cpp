// Finite-element isosurfaces beside VTK's: the same .vtu (higher-order hexahedra and
// tetrahedra with random node values; the left ventricle of HeartModel.h) contoured by
// Follicle in element space and by vtkContourFilter (VTK 9.1: linear subdivision of each
// cell), VTK's output merged exactly (equal coordinates), both counted with
// computeMeshTopology. Truth for the random blocks: the elements' interpolant sampled finely.
// Follicle must match the truth and leave no hole; VTK's numbers are printed for
// doc/ISOSURFACE.md, and the suite must be able to tell them apart.
#include "MeshConversion.h"
#include "UnstructuredGrids.h"
#include "VolumeFiles.h"

#include "hair/iso/ElementMesh.h"
#include "hair/iso/Isosurface.h"
#include "hair/surface/MeshTopology.h"

#include "ElementBlocks.h"
#include "HeartModel.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <vtkContourFilter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <array>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace
{
/// Triangles of a VTK contour with exactly coincident points merged.
hair::TriangleMesh mergedMesh(vtkPolyData* polyData)
{
  const hair::PolygonSoup soup = follicle::toPolygonSoup(polyData, "vtk");
  hair::TriangleMesh mesh;
  std::map<std::tuple<float, float, float>, std::uint32_t> index;
  std::vector<std::uint32_t> remap(soup.positions.size());
  for (std::size_t i = 0; i < soup.positions.size(); ++i)
  {
    const glm::vec3& p = soup.positions[i];
    const auto [it, added] =
      index.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<std::uint32_t>(index.size()));
    if (added)
    {
      mesh.positions.push_back(p);
    }
    remap[i] = it->second;
  }
  for (const auto& polygon : soup.polygons)
  {
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    {
      const std::array<std::uint32_t, 3> f = {
        remap[polygon[0]], remap[polygon[k]], remap[polygon[k + 1]]
      };
      if (f[0] != f[1] && f[1] != f[2] && f[0] != f[2])
      {
        mesh.faces.push_back(f);
      }
    }
  }
  return mesh;
}

/// Boundary edges (one face) whose ends are not both on the domain's boundary: holes.
std::size_t holes(const hair::TriangleMesh& mesh,
  const std::function<bool(const glm::vec3&)>& onDomainBoundary)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& f : mesh.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = f[static_cast<std::size_t>(k)];
      const std::uint32_t b = f[static_cast<std::size_t>((k + 1) % 3)];
      ++edges[{ std::min(a, b), std::max(a, b) }];
    }
  }
  std::size_t count = 0;
  for (const auto& [edge, faces] : edges)
  {
    count += faces == 1 &&
        !(onDomainBoundary(mesh.positions[edge.first]) &&
          onDomainBoundary(mesh.positions[edge.second]))
      ? 1
      : 0;
  }
  return count;
}

struct Case
{
  std::string name;
  hair::ElementMesh mesh;
  float iso;
  std::function<bool(const glm::vec3&)> onBoundary;
  std::optional<hair::MeshTopology> truth;
};

std::string outputPath(const std::string& name)
{
  return std::string(FOLLICLE_TEST_OUTPUT_DIR) + "/" + name;
}
} // namespace

TEST(VtkElements, TopologyBesideVtkContourFilter)
{
  using hair::CellType;
  std::vector<Case> cases;
  const struct
  {
    const char* name;
    CellType type;
    int order;
    int n;
    int per;
  } blocks[] = {
    { "quadratic hexahedra (20 nodes)", CellType::QuadraticHexahedron, 2, 4, 16 },
    { "triquadratic hexahedra", CellType::TriquadraticHexahedron, 2, 4, 16 },
    { "Lagrange hexahedra, order 3", CellType::LagrangeHexahedron, 3, 3, 48 },
    { "quadratic tetrahedra", CellType::QuadraticTetra, 2, 3, 16 },
    { "Lagrange tetrahedra, order 3", CellType::LagrangeTetrahedron, 3, 3, 48 },
  };
  for (const auto& b : blocks)
  {
    for (unsigned seed = 1; seed <= 2; ++seed)
    {
      std::mt19937 rng(seed);
      const int n = b.n;
      const auto value = [&](const glm::dvec3& q, std::size_t)
      {
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const double v = u(rng);
        for (int a = 0; a < 3; ++a)
        {
          if (q[a] <= 0.0 || q[a] >= n)
          {
            return -1.0;
          }
        }
        return v;
      };
      Case c;
      c.name = std::string(b.name) + " (" + std::to_string(n * n * n) + " cubes, seed " +
        std::to_string(seed) + ")";
      c.mesh = follicle::test::elementBlock(
        b.type, b.order, n, n, n, [](const glm::dvec3& q) { return q; }, value);
      c.iso = 0.05f;
      c.onBoundary = [](const glm::vec3&) { return false; }; // every surface is closed
      c.truth = hair::computeMeshTopology(follicle::test::isTetType(b.type)
          ? hair::extractIsosurface(follicle::test::resampleTetBlock(c.mesh, n, n, n, b.per), c.iso)
          : hair::extractIsosurface(
              follicle::test::resampleBlock(c.mesh, b.type, n, n, n, b.per), c.iso));
      cases.push_back(std::move(c));
    }
  }
  const auto onWall = [](const glm::vec3& p)
  {
    // VTK's vertices on the wall's boundary lie on chords of the curved faces: a tolerance of
    // 3 % of the wall's thickness and of its length.
    return follicle::test::heartBoundaryDistance(follicle::test::heartWallPoint(p)) < 0.03;
  };
  for (const auto& [name, infarct, iso] :
    { std::make_tuple("healthy heart, E_cc = -0.2", false, -0.2f),
      std::make_tuple("infarcted heart, E_cc = -0.2", true, -0.2f),
      std::make_tuple("healthy heart, E_cc = -0.1", false, -0.1f),
      std::make_tuple("infarcted heart, E_cc = -0.1", true, -0.1f),
      std::make_tuple("infarcted heart, E_cc = 0", true, 0.0f) })
  {
    cases.push_back({ name, follicle::test::heartMesh(infarct), iso, onWall, std::nullopt });
  }

  std::printf("| volume (.vtu) | truth χ, components | Follicle χ, components, holes | "
              "vtkContourFilter χ, components, holes, non-manifold edges |\n"
              "| --- | --- | --- | --- |\n");
  int vtkWrong = 0;
  for (std::size_t i = 0; i < cases.size(); ++i)
  {
    const Case& c = cases[i];
    SCOPED_TRACE(c.name);
    const std::string path = outputPath("elements_" + std::to_string(i) + ".vtu");
    follicle::writeUnstructuredGrid(c.mesh, path);

    const hair::TriangleMesh ours = hair::extractIsosurface(follicle::readVolumeFile(path), c.iso);
    const hair::MeshTopology t = hair::computeMeshTopology(ours);
    const std::size_t ourHoles = holes(ours, c.onBoundary);
    EXPECT_EQ(ourHoles, 0u);
    EXPECT_EQ(t.nonManifoldEdges, 0u);
    EXPECT_EQ(t.misorientedEdges, 0u);
    if (c.truth)
    {
      EXPECT_EQ(t.eulerCharacteristic, c.truth->eulerCharacteristic);
      EXPECT_EQ(t.components, c.truth->components);
    }

    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    vtkNew<vtkContourFilter> contour;
    contour->SetInputConnection(reader->GetOutputPort());
    contour->SetValue(0, c.iso);
    contour->Update();
    const hair::TriangleMesh theirs = mergedMesh(contour->GetOutput());
    const hair::MeshTopology v = hair::computeMeshTopology(theirs);
    const std::size_t theirHoles = holes(theirs, c.onBoundary);
    vtkWrong += theirHoles > 0 || v.nonManifoldEdges > 0 ||
        (c.truth &&
          (v.eulerCharacteristic != c.truth->eulerCharacteristic ||
            v.components != c.truth->components))
      ? 1
      : 0;
    const std::string truth = c.truth
      ? std::to_string(c.truth->eulerCharacteristic) + ", " + std::to_string(c.truth->components)
      : std::string("—");
    std::printf("| %s | %s | %lld, %zu, %zu | %lld, %zu, %zu, %zu |\n",
      c.name.c_str(),
      truth.c_str(),
      t.eulerCharacteristic,
      t.components,
      ourHoles,
      v.eulerCharacteristic,
      v.components,
      theirHoles,
      v.nonManifoldEdges);
  }
  EXPECT_GT(vtkWrong, 0);
}
