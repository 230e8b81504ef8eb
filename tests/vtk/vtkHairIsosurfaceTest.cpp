// Volumes read through VTK, and Follicle's isosurfaces beside VTK's own (vtkMarchingCubes,
// vtkContourFilter) on fields whose trilinear topology is known, and on curved hexahedra.
#include "MeshConversion.h"
#include "VolumeFiles.h"
#include "vtkHairVolumeReader.h"

#include "hair/core/Error.h"
#include "hair/iso/Isosurface.h"
#include "hair/iso/ScalarField.h"
#include "hair/surface/MeshTopology.h"

#include "PaddedCell.h"
#include "ProlateShell.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <gtest/gtest.h>
#include <vtkCallbackCommand.h>
#include <vtkCellLocator.h>
#include <vtkCommand.h>
#include <vtkContourFilter.h>
#include <vtkDataSet.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkGenericCell.h>
#include <vtkImageData.h>
#include <vtkMarchingCubes.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLStructuredGridWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

namespace
{
std::string outputPath(const std::string& name)
{
  return std::string(FOLLICLE_TEST_OUTPUT_DIR) + "/" + name;
}

hair::RegularGrid sampleGrid(std::array<int, 3> dims,
  glm::dvec3 lo,
  glm::dvec3 hi,
  const std::function<double(glm::dvec3)>& f)
{
  hair::RegularGrid grid;
  grid.dims = dims;
  grid.origin = lo;
  grid.spacing = (hi - lo) / glm::dvec3(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  grid.values.resize(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        grid.values[grid.index(i, j, k)] = static_cast<float>(f(grid.point(i, j, k)));
  return grid;
}

hair::RegularGrid sampleCube(int n,
  double lo,
  double hi,
  const std::function<double(glm::dvec3)>& f)
{
  return sampleGrid({ n, n, n }, glm::dvec3(lo), glm::dvec3(hi), f);
}

/// The trilinear interpolant of @p grid sampled @p factor times finer (its topology resolved).
hair::RegularGrid refine(const hair::RegularGrid& grid, int factor)
{
  hair::RegularGrid fine;
  for (std::size_t a = 0; a < 3; ++a)
  {
    fine.dims[a] = (grid.dims[a] - 1) * factor + 1;
  }
  fine.origin = grid.origin;
  fine.spacing = grid.spacing / static_cast<double>(factor);
  fine.values.resize(static_cast<std::size_t>(fine.dims[0]) * fine.dims[1] * fine.dims[2]);
  for (int k = 0; k < fine.dims[2]; ++k)
    for (int j = 0; j < fine.dims[1]; ++j)
      for (int i = 0; i < fine.dims[0]; ++i)
      {
        const int idx[3] = { i, j, k };
        int c[3];
        double t[3];
        for (int a = 0; a < 3; ++a)
        {
          c[a] = std::min(idx[a] / factor, grid.dims[static_cast<std::size_t>(a)] - 2);
          t[a] = static_cast<double>(idx[a] - c[a] * factor) / factor;
        }
        double v = 0.0;
        for (int corner = 0; corner < 8; ++corner)
        {
          const int o[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
          const double w = (o[0] != 0 ? t[0] : 1.0 - t[0]) * (o[1] != 0 ? t[1] : 1.0 - t[1]) *
            (o[2] != 0 ? t[2] : 1.0 - t[2]);
          v += w * grid.values[grid.index(c[0] + o[0], c[1] + o[1], c[2] + o[2])];
        }
        fine.values[fine.index(i, j, k)] = static_cast<float>(v);
      }
  return fine;
}

hair::TriangleMesh toMesh(vtkPolyData* polyData)
{
  const hair::PolygonSoup soup = follicle::toPolygonSoup(polyData, "vtk");
  hair::TriangleMesh mesh;
  mesh.positions = soup.positions;
  for (const auto& polygon : soup.polygons)
  {
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    {
      mesh.faces.push_back({ polygon[0], polygon[k], polygon[k + 1] });
    }
  }
  return mesh;
}

/// Topology plus the boundary edges that are holes: not on the border of the grid's box.
struct Counts
{
  hair::MeshTopology topology;
  std::size_t holes = 0;
};

Counts countsOf(const hair::TriangleMesh& mesh, const hair::RegularGrid& grid)
{
  Counts counts;
  counts.topology = hair::computeMeshTopology(mesh);
  const glm::dvec3 lo = grid.origin;
  const glm::dvec3 hi =
    grid.origin + glm::dvec3(grid.dims[0] - 1, grid.dims[1] - 1, grid.dims[2] - 1) * grid.spacing;
  const double eps = 1e-4 * glm::length(hi - lo);
  const auto onBorder = [&](const glm::vec3& p)
  {
    for (int a = 0; a < 3; ++a)
    {
      if (std::abs(p[a] - lo[a]) < eps || std::abs(p[a] - hi[a]) < eps)
      {
        return true;
      }
    }
    return false;
  };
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
  for (const auto& [edge, faces] : edges)
  {
    if (faces == 1 &&
      !(onBorder(mesh.positions[edge.first]) && onBorder(mesh.positions[edge.second])))
    {
      ++counts.holes;
    }
  }
  return counts;
}

struct Field
{
  std::string name;
  hair::RegularGrid grid;
  float iso;
};

using follicle::test::paddedCell;

std::vector<Field> testFields()
{
  std::vector<Field> fields;
  // One cell per ambiguous Marching Cubes case, padded with outside values so surfaces close.
  const std::vector<std::pair<std::string, std::array<float, 8>>> cells = {
    { "MC 3 (face joins)", { 1, -0.2f, 1, -0.2f, -1, -1, -1, -1 } },
    { "MC 4 (tunnel)", { 1, -0.1f, -0.1f, -0.1f, -0.1f, -0.1f, 1, -0.1f } },
    { "MC 6 (face joins)", { 1, 1, -0.2f, -1, -1, -0.2f, 1, -1 } },
    { "MC 7 (faces join)", { 1, -0.2f, 1, -0.2f, -0.2f, -1, -1, 1 } },
    { "MC 10 (faces join)", { 1, -0.5f, -1, 0.2f, -1, 0.2f, 1, -0.5f } },
    { "MC 12 (face joins)", { 1, 1, -0.2f, -1, -1, -0.2f, 1, 1 } },
    { "MC 13 (faces join)", { 1, -0.2f, 1, -0.2f, -1, 1, -1, 1 } },
  };
  for (const auto& [name, cell] : cells)
  {
    fields.push_back({ name, paddedCell(cell), 0.0f });
  }
  const double h = 2.0 / 20.0;
  fields.push_back({ "two nearly touching spheres",
    sampleCube(21,
      -1.0,
      1.0,
      [h](glm::dvec3 p)
      {
        const glm::dvec3 c(0.5 * h + 0.45, 0.0, 0.0);
        return 0.45 - std::min(glm::length(p - c), glm::length(p + c)) - 0.15 * h;
      }),
    0.0f });
  // Touching along a diagonal: the gap between them falls on ambiguous faces.
  fields.push_back({ "two spheres, diagonal gap",
    sampleCube(17,
      -1.0,
      1.0,
      [](glm::dvec3 p)
      {
        const glm::dvec3 c(0.3, 0.3, 0.0);
        return std::max(0.42 - glm::length(p - c), 0.42 - glm::length(p + c));
      }),
    0.0f });
  fields.push_back({ "torus",
    sampleCube(25,
      -1.0,
      1.0,
      [](glm::dvec3 p) { return 0.09 - (std::pow(0.6 - std::hypot(p.x, p.y), 2.0) + p.z * p.z); }),
    0.0f });
  fields.push_back({ "saddle grid (Schwarz P)",
    sampleCube(17,
      0.0,
      4.0 * std::numbers::pi,
      [](glm::dvec3 p) { return std::cos(p.x) + std::cos(p.y) + std::cos(p.z); }),
    0.3f });
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  hair::RegularGrid noise;
  noise.dims = { 12, 12, 12 };
  noise.values.resize(12 * 12 * 12);
  for (float& v : noise.values)
  {
    v = u(rng);
  }
  fields.push_back({ "random values", noise, 0.1f });
  return fields;
}
} // namespace

TEST(VtkVolumeReader, RoundTripsVtiAndMha)
{
  const hair::RegularGrid grid = sampleGrid({ 5, 6, 7 },
    glm::dvec3(-1.0, 0.5, 2.0),
    glm::dvec3(1.0, 1.5, 3.0),
    [](glm::dvec3 p) { return p.x + 2.0 * p.y - p.z; });
  for (const std::string name : { "roundtrip.vti", "roundtrip.mha" })
  {
    SCOPED_TRACE(name);
    const std::string path = outputPath(name);
    follicle::writeVolumeFile(grid, path);
    const hair::Volume volume = follicle::readVolumeFile(path);
    ASSERT_TRUE(volume.grid.has_value());
    EXPECT_FALSE(volume.hexes.has_value());
    EXPECT_EQ(volume.source, path);
    EXPECT_EQ(volume.grid->dims, grid.dims);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_NEAR(volume.grid->origin[a], grid.origin[a], 1e-6);
      EXPECT_NEAR(volume.grid->spacing[a], grid.spacing[a], 1e-6);
    }
    EXPECT_EQ(volume.grid->values, grid.values);
  }
}

TEST(VtkVolumeReader, RejectsWhatIsNoVolume)
{
  const auto expectError = [](const std::string& path, const std::string& words)
  {
    try
    {
      follicle::readVolumeFile(path);
      ADD_FAILURE() << path << ": no error";
    }
    catch (const hair::Error& e)
    {
      const std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find(words), std::string::npos) << message;
    }
  };
  expectError(outputPath("no_such_volume.vti"), "no such file");
  const std::string text = outputPath("not_a_volume.vti");
  {
    std::FILE* f = std::fopen(text.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("this is not XML\n", f);
    std::fclose(f);
  }
  expectError(text, "cannot read");
  const std::string stl = outputPath("volume.stl");
  std::filesystem::copy_file(text, stl, std::filesystem::copy_options::overwrite_existing);
  expectError(stl, "unknown volume format");

  const auto writeImage = [](vtkImageData* image, const std::string& path)
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(image);
    ASSERT_EQ(writer->Write(), 1);
  };
  vtkNew<vtkImageData> flat;
  flat->SetDimensions(8, 8, 1);
  vtkNew<vtkFloatArray> flatValues;
  flatValues->SetNumberOfTuples(64);
  flatValues->Fill(1.0);
  flat->GetPointData()->SetScalars(flatValues);
  writeImage(flat, outputPath("flat.vti"));
  expectError(outputPath("flat.vti"), "not a 3D volume");

  vtkNew<vtkImageData> vectors;
  vectors->SetDimensions(4, 4, 4);
  vtkNew<vtkFloatArray> vectorValues;
  vectorValues->SetNumberOfComponents(3);
  vectorValues->SetNumberOfTuples(64);
  vectorValues->Fill(1.0);
  vectors->GetPointData()->SetScalars(vectorValues);
  writeImage(vectors, outputPath("vectors.vti"));
  expectError(outputPath("vectors.vti"), "3 components");

  vtkNew<vtkImageData> empty;
  empty->SetDimensions(4, 4, 4);
  writeImage(empty, outputPath("empty.vti"));
  expectError(outputPath("empty.vti"), "no point scalars");
}

namespace
{
using follicle::test::wallBump;

double strainLike(const glm::dvec3& p)
{
  return 0.3 * std::hypot(p.x, p.y) + 0.2 * p.z + 0.04 * std::sin(3.0 * std::atan2(p.y, p.x));
}

/// A thick ellipsoidal shell in prolate spheroidal coordinates as a VTK structured grid, its
/// θ seam duplicated as a file would hold it.
vtkSmartPointer<vtkStructuredGrid> ventricleGrid(int nl,
  int nm,
  int nt,
  const std::function<double(glm::dvec3)>& field)
{
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(nl + 1, nm + 1, nt + 1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> values;
  values->SetName("strain");
  for (int k = 0; k <= nt; ++k)
    for (int j = 0; j <= nm; ++j)
      for (int i = 0; i <= nl; ++i)
      {
        const glm::dvec3 p = follicle::test::prolateShellNode(i, j, k, nl, nm, nt).position;
        points->InsertNextPoint(p.x, p.y, p.z);
        values->InsertNextValue(static_cast<float>(field(p)));
      }
  grid->SetPoints(points);
  grid->GetPointData()->SetScalars(values);
  return grid;
}

/**
 * The finite-element field of @p grid (trilinear in each curved hexahedron) resampled on a
 * regular grid over [lo, hi]: each point is located in its element by inverting the prolate
 * spheroidal coordinates, then by Newton iterations on the element's trilinear geometry map.
 * Points outside the shell take @p outside's value (the smooth field), so no false surface
 * appears at the wall.
 */
hair::RegularGrid resampleElements(vtkStructuredGrid* grid,
  int n,
  glm::dvec3 lo,
  glm::dvec3 hi,
  const std::function<double(glm::dvec3)>& outside)
{
  int dims[3];
  grid->GetDimensions(dims);
  const int nl = dims[0] - 1;
  const int nm = dims[1] - 1;
  const int nt = dims[2] - 1;
  vtkDataArray* values = grid->GetPointData()->GetScalars();
  const auto node = [&](int i, int j, int k)
  {
    double p[3];
    const vtkIdType id = i + dims[0] * (j + dims[1] * k);
    grid->GetPoint(id, p);
    return std::pair<glm::dvec3, double>(glm::dvec3(p[0], p[1], p[2]), values->GetComponent(id, 0));
  };
  return sampleGrid({ n, n, n },
    lo,
    hi,
    [&](glm::dvec3 x)
    {
      const double d1 = glm::length(x - glm::dvec3(0, 0, 1));
      const double d2 = glm::length(x - glm::dvec3(0, 0, -1));
      const double l = std::acosh(std::max(1.0, 0.5 * (d1 + d2)));
      const double m = std::acos(std::clamp(0.5 * (d2 - d1), -1.0, 1.0));
      double t = std::atan2(x.y, x.x);
      t = t < 0.0 ? t + 2.0 * std::numbers::pi : t;
      using namespace follicle::test;
      glm::dvec3 f((l - kShellLambdaMin) / (kShellLambdaMax - kShellLambdaMin) * nl,
        (m - kShellMuMin) / (kShellMuMax - kShellMuMin) * nm,
        t / (2.0 * std::numbers::pi) * nt);
      if (f.x < 0.0 || f.x > nl || f.y < 0.0 || f.y > nm)
      {
        return outside(x);
      }
      int e[3] = { std::min(static_cast<int>(f.x), nl - 1),
        std::min(static_cast<int>(f.y), nm - 1),
        std::min(static_cast<int>(f.z), nt - 1) };
      glm::dvec3 p = f - glm::dvec3(e[0], e[1], e[2]);
      for (int attempt = 0; attempt < 3; ++attempt)
      {
        std::pair<glm::dvec3, double> c[8];
        for (int corner = 0; corner < 8; ++corner)
        {
          c[corner] =
            node(e[0] + (corner & 1), e[1] + ((corner >> 1) & 1), e[2] + ((corner >> 2) & 1));
        }
        for (int iteration = 0; iteration < 8; ++iteration)
        {
          glm::dvec3 y(0.0);
          glm::dmat3 jac(0.0);
          for (int corner = 0; corner < 8; ++corner)
          {
            const int o[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
            double w[3];
            double s[3];
            for (int a = 0; a < 3; ++a)
            {
              w[a] = o[a] != 0 ? p[a] : 1.0 - p[a];
              s[a] = o[a] != 0 ? 1.0 : -1.0;
            }
            y += w[0] * w[1] * w[2] * c[corner].first;
            jac[0] += s[0] * w[1] * w[2] * c[corner].first;
            jac[1] += w[0] * s[1] * w[2] * c[corner].first;
            jac[2] += w[0] * w[1] * s[2] * c[corner].first;
          }
          p -= glm::inverse(jac) * (y - x);
        }
        bool moved = false;
        for (int a = 0; a < 3; ++a)
        {
          const int limit = a == 0 ? nl : a == 1 ? nm : nt;
          if (p[a] < -1e-9 && e[a] > 0)
          {
            --e[a];
            p[a] += 1.0;
            moved = true;
          }
          else if (p[a] > 1.0 + 1e-9 && e[a] + 1 < limit)
          {
            ++e[a];
            p[a] -= 1.0;
            moved = true;
          }
        }
        if (!moved)
        {
          double v = 0.0;
          for (int corner = 0; corner < 8; ++corner)
          {
            const int o[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
            v += (o[0] != 0 ? p.x : 1.0 - p.x) * (o[1] != 0 ? p.y : 1.0 - p.y) *
              (o[2] != 0 ? p.z : 1.0 - p.z) * c[corner].second;
          }
          return v;
        }
      }
      return outside(x);
    });
}

/// Mean and largest distance from triangle centroids and vertices of @p mesh to @p reference.
std::pair<double, double> distanceTo(const hair::TriangleMesh& mesh, vtkPolyData* reference)
{
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(reference);
  locator->BuildLocator();
  double sum = 0.0;
  double worst = 0.0;
  std::size_t count = 0;
  vtkNew<vtkGenericCell> cell;
  const auto measure = [&](const glm::dvec3& p)
  {
    double x[3] = { p.x, p.y, p.z };
    double closest[3];
    vtkIdType cellId = 0;
    int subId = 0;
    double d2 = 0.0;
    locator->FindClosestPoint(x, closest, cell, cellId, subId, d2);
    sum += std::sqrt(d2);
    worst = std::max(worst, std::sqrt(d2));
    ++count;
  };
  for (const auto& f : mesh.faces)
  {
    measure((glm::dvec3(mesh.positions[f[0]]) + glm::dvec3(mesh.positions[f[1]]) +
              glm::dvec3(mesh.positions[f[2]])) /
      3.0);
  }
  for (const glm::vec3& p : mesh.positions)
  {
    measure(glm::dvec3(p));
  }
  return { sum / static_cast<double>(count), worst };
}
} // namespace

TEST(VtkVolumeReader, MergesTheSeamOfAPeriodicStructuredGrid)
{
  const hair::Volume volume =
    follicle::toVolume(ventricleGrid(6, 16, 32, wallBump), "ventricle.vts");
  ASSERT_TRUE(volume.hexes.has_value());
  EXPECT_EQ(volume.hexes->nodes.size(), 7u * 17u * 32u); // the θ = 2π layer merged into θ = 0
  EXPECT_EQ(volume.hexes->elements.size(), 6u * 16u * 32u);
  const hair::MeshTopology t = hair::computeMeshTopology(hair::extractIsosurface(volume, 0.5f));
  EXPECT_EQ(t.boundaryEdges, 0u);
  EXPECT_EQ(t.nonManifoldEdges, 0u);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.eulerCharacteristic, 2);
}

TEST(VtkVolumeReader, KeepsTheDirectionOfAnOrientedImage)
{
  // A sphere of radius 0.5 around index (6, 6, 6) of a 13³ image with spacing 0.1, origin
  // (1, 0, 0) and a quarter turn about z: its world centre is (1 − 0.6, 0.6, 0.6).
  const hair::RegularGrid grid =
    sampleCube(13, 0.0, 1.2, [](glm::dvec3 p) { return 0.5 - glm::length(p - glm::dvec3(0.6)); });
  const vtkSmartPointer<vtkImageData> image = follicle::toImageData(grid);
  image->SetOrigin(1.0, 0.0, 0.0);
  image->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
  const hair::Volume volume = follicle::toVolume(image, "turned.vti");
  ASSERT_TRUE(volume.hexes.has_value());
  const hair::TriangleMesh mesh = hair::extractIsosurface(volume, 0.0f);
  const hair::MeshTopology t = hair::computeMeshTopology(mesh);
  EXPECT_EQ(t.boundaryEdges, 0u);
  EXPECT_EQ(t.eulerCharacteristic, 2);
  for (const glm::vec3& p : mesh.positions)
  {
    EXPECT_NEAR(glm::length(glm::dvec3(p) - glm::dvec3(0.4, 0.6, 0.6)), 0.5, 0.02);
  }
}

// The reader as a pipeline source: its output is the file's own data set, feeds a VTK filter
// as the same data handed over in memory does, and keeps an oriented image's direction.
TEST(VtkVolumeReader, GivesAPipelineTheFilesDataSet)
{
  const hair::RegularGrid grid = sampleGrid({ 9, 10, 11 },
    glm::dvec3(-1.0),
    glm::dvec3(1.0, 1.2, 1.4),
    [](glm::dvec3 p) { return 0.8 - glm::length(p); });
  vtkNew<vtkContourFilter> direct;
  direct->SetInputData(follicle::toImageData(grid));
  direct->SetValue(0, 0.0);
  direct->Update();
  ASSERT_GT(direct->GetOutput()->GetNumberOfPoints(), 0);
  for (const std::string name : { "pipeline.vti", "pipeline.mha" })
  {
    SCOPED_TRACE(name);
    const std::string path = outputPath(name);
    follicle::writeVolumeFile(grid, path);
    vtkNew<vtkHairVolumeReader> reader;
    reader->SetFileName(path.c_str());
    vtkNew<vtkContourFilter> contour;
    contour->SetInputConnection(reader->GetOutputPort());
    contour->SetValue(0, 0.0);
    contour->Update();
    EXPECT_TRUE(reader->GetErrorMessage().empty()) << reader->GetErrorMessage();
    auto* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
    ASSERT_NE(image, nullptr);
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], 9);
    EXPECT_EQ(dims[2], 11);
    EXPECT_EQ(contour->GetOutput()->GetNumberOfPoints(), direct->GetOutput()->GetNumberOfPoints());
    EXPECT_EQ(contour->GetOutput()->GetNumberOfCells(), direct->GetOutput()->GetNumberOfCells());
  }

  const std::string vts = outputPath("pipeline.vts");
  {
    vtkNew<vtkXMLStructuredGridWriter> writer;
    writer->SetFileName(vts.c_str());
    writer->SetInputData(ventricleGrid(3, 8, 16, wallBump));
    ASSERT_EQ(writer->Write(), 1);
  }
  vtkNew<vtkHairVolumeReader> reader;
  reader->SetFileName(vts.c_str());
  reader->Update();
  auto* structured = vtkStructuredGrid::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(structured, nullptr) << reader->GetErrorMessage();
  EXPECT_EQ(structured->GetNumberOfPoints(), 4 * 9 * 17);
  // readVolumeFile of the file is toVolume of what the file holds.
  const hair::Volume fromFile = follicle::readVolumeFile(vts);
  const hair::Volume inMemory = follicle::toVolume(ventricleGrid(3, 8, 16, wallBump), vts);
  ASSERT_TRUE(fromFile.hexes.has_value());
  EXPECT_EQ(fromFile.hexes->nodes, inMemory.hexes->nodes);
  EXPECT_EQ(fromFile.hexes->values, inMemory.hexes->values);

  // An image turned a quarter about z keeps its turn through the file.
  const vtkSmartPointer<vtkImageData> turned = follicle::toImageData(grid);
  turned->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
  const std::string turnedPath = outputPath("pipeline_turned.vti");
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetFileName(turnedPath.c_str());
    writer->SetInputData(turned);
    ASSERT_EQ(writer->Write(), 1);
  }
  vtkNew<vtkHairVolumeReader> turnedReader;
  turnedReader->SetFileName(turnedPath.c_str());
  turnedReader->Update();
  auto* turnedImage = vtkImageData::SafeDownCast(turnedReader->GetOutputDataObject(0));
  ASSERT_NE(turnedImage, nullptr);
  EXPECT_EQ(turnedImage->GetDirectionMatrix()->GetElement(0, 1), -1.0);
  EXPECT_TRUE(follicle::readVolumeFile(turnedPath).hexes.has_value());
}

TEST(VtkVolumeReader, CanReadFileByExtensionAndHeader)
{
  const hair::RegularGrid grid =
    sampleGrid({ 3, 3, 3 }, glm::dvec3(0.0), glm::dvec3(1.0), [](glm::dvec3 p) { return p.x; });
  for (const std::string name : { "can_read.vti", "can_read.mha" })
  {
    const std::string path = outputPath(name);
    follicle::writeVolumeFile(grid, path);
    EXPECT_EQ(vtkHairVolumeReader::CanReadFile(path.c_str()), 1) << name;
  }
  const std::string text = outputPath("can_read_text.vti");
  std::FILE* f = std::fopen(text.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("this is not XML\n", f);
  std::fclose(f);
  EXPECT_EQ(vtkHairVolumeReader::CanReadFile(text.c_str()), 0);
  const std::string wrongKind = outputPath("can_read_image.vts");
  std::filesystem::copy_file(
    outputPath("can_read.vti"), wrongKind, std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(vtkHairVolumeReader::CanReadFile(wrongKind.c_str()), 0) << "image data named .vts";
  const std::string stl = outputPath("can_read.stl");
  std::filesystem::copy_file(
    outputPath("can_read.vti"), stl, std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(vtkHairVolumeReader::CanReadFile(stl.c_str()), 0);
  EXPECT_EQ(vtkHairVolumeReader::CanReadFile(outputPath("can_read_missing.vti").c_str()), 0);
  EXPECT_EQ(vtkHairVolumeReader::CanReadFile(nullptr), 0);
}

TEST(VtkVolumeReader, ReportsTheFileAndTheProblem)
{
  const std::string missing = outputPath("report_missing.vti");
  vtkNew<vtkHairVolumeReader> reader;
  vtkNew<vtkCallbackCommand> quiet; // keeps the expected error off stderr
  reader->AddObserver(vtkCommand::ErrorEvent, quiet);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  reader->SetFileName(missing.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorMessage(), missing + ": no such file");
  auto* output = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  EXPECT_TRUE(output == nullptr || output->GetNumberOfPoints() == 0);
  try
  {
    follicle::readVolumeFile(missing);
    ADD_FAILURE() << "no error";
  }
  catch (const hair::Error& e)
  {
    EXPECT_EQ(std::string(e.what()), reader->GetErrorMessage());
  }
  std::ostringstream printed;
  reader->Print(printed);
  EXPECT_NE(printed.str().find("FileName: " + missing), std::string::npos) << printed.str();
}

TEST(VtkIsosurface, TopologyBesideVtkMarchingCubesAndContourFilter)
{
  std::printf("| field | trilinear truth (χ, components) | Follicle χ, components, holes, "
              "non-manifold | vtkMarchingCubes χ, components, holes | vtkContourFilter χ, "
              "components, holes |\n| --- | --- | --- | --- | --- |\n");
  int vtkWrong = 0;
  for (const Field& field : testFields())
  {
    SCOPED_TRACE(field.name);
    const Counts truth =
      countsOf(hair::extractIsosurface(refine(field.grid, 8), field.iso), refine(field.grid, 8));
    const Counts ours = countsOf(hair::extractIsosurface(field.grid, field.iso), field.grid);
    EXPECT_EQ(ours.holes, 0u);
    EXPECT_EQ(ours.topology.nonManifoldEdges, 0u);
    EXPECT_EQ(ours.topology.misorientedEdges, 0u);
    EXPECT_EQ(ours.topology.eulerCharacteristic, truth.topology.eulerCharacteristic);
    EXPECT_EQ(ours.topology.components, truth.topology.components);

    const vtkSmartPointer<vtkImageData> image = follicle::toImageData(field.grid);
    vtkNew<vtkMarchingCubes> cubes;
    cubes->SetInputData(image);
    cubes->SetValue(0, field.iso);
    cubes->Update();
    const Counts mc = countsOf(toMesh(cubes->GetOutput()), field.grid);
    vtkNew<vtkContourFilter> contour;
    contour->SetInputData(image);
    contour->SetValue(0, field.iso);
    contour->Update();
    const Counts cf = countsOf(toMesh(contour->GetOutput()), field.grid);
    vtkWrong += mc.holes > 0 ||
        mc.topology.eulerCharacteristic != truth.topology.eulerCharacteristic ||
        mc.topology.components != truth.topology.components
      ? 1
      : 0;
    std::printf("| %s | %lld, %zu | %lld, %zu, %zu, %zu | %lld, %zu, %zu | %lld, %zu, %zu |\n",
      field.name.c_str(),
      truth.topology.eulerCharacteristic,
      truth.topology.components,
      ours.topology.eulerCharacteristic,
      ours.topology.components,
      ours.holes,
      ours.topology.nonManifoldEdges,
      mc.topology.eulerCharacteristic,
      mc.topology.components,
      mc.holes,
      cf.topology.eulerCharacteristic,
      cf.topology.components,
      cf.holes);
  }
  // The suite must be able to tell: Marching Cubes' table gets some of these fields wrong.
  EXPECT_GT(vtkWrong, 0);
}

TEST(VtkIsosurface, CurvilinearShellAgainstFineGridAndVtkContour)
{
  struct Case
  {
    const char* name;
    std::function<double(glm::dvec3)> field;
    float iso;
    glm::dvec3 lo;
    glm::dvec3 hi;
  };
  const std::vector<Case> cases = {
    { "bump in the wall", wallBump, 0.5f, glm::dvec3(0.45, -0.4, 0.2), glm::dvec3(1.2, 0.4, 0.9) },
    { "strain-like field",
      strainLike,
      0.25f,
      glm::dvec3(-1.3, -1.3, -1.0),
      glm::dvec3(1.3, 1.3, 1.4) },
  };
  std::printf("| field | Follicle (element space) mean / max distance | vtkContourFilter on the "
              "structured grid mean / max |\n| --- | --- | --- |\n");
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.name);
    const vtkSmartPointer<vtkStructuredGrid> grid = ventricleGrid(6, 16, 32, c.field);
    const hair::TriangleMesh ours =
      hair::extractIsosurface(follicle::toVolume(grid, c.name), c.iso);
    vtkNew<vtkContourFilter> contour;
    contour->SetInputData(grid);
    contour->SetValue(0, c.iso);
    contour->Update();
    const hair::TriangleMesh theirs = toMesh(contour->GetOutput());
    // The reference: the elements' field resampled on a fine regular grid.
    const hair::TriangleMesh fine =
      hair::extractIsosurface(resampleElements(grid, 120, c.lo, c.hi, c.field), c.iso);
    const vtkSmartPointer<vtkPolyData> reference = follicle::toPolyData(fine);
    const auto [oursMean, oursMax] = distanceTo(ours, reference);
    const auto [theirsMean, theirsMax] = distanceTo(theirs, reference);
    std::printf(
      "| %s | %.5f / %.5f | %.5f / %.5f |\n", c.name, oursMean, oursMax, theirsMean, theirsMax);
    ASSERT_GT(ours.faces.size(), 50u);
    // Element-space extraction follows the curved elements at least as well as flat triangles.
    EXPECT_LT(oursMean, theirsMean);
    EXPECT_LT(oursMax, 0.05);
    const hair::MeshTopology t = hair::computeMeshTopology(ours);
    EXPECT_EQ(t.nonManifoldEdges, 0u);
  }
}
