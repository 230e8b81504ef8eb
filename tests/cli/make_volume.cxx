// follicle_make_volume KIND OUT: writes a small scalar volume that the isosurface tests read.
//   blobs      three metaballs in [-0.5, 0.5]^3 (48^3, .vti or .mha); inside above 0.5
//   ventricle  a thick ellipsoidal shell in prolate spheroidal coordinates as a curvilinear
//              grid (.vts), its θ seam duplicated, with a smooth bump in the wall; iso 0.5
//   flat       a 2D image (16 x 16 x 1), which is no volume
//   empty      a 3D image without point data
// Finite elements (.vtu, or .vtk for a legacy file), each a closed surface at iso 0:
//   triquadratic   a sphere-like field in 3 x 3 x 3 triquadratic hexahedra
//   lagrange-tet   the same in cubic Lagrange tetrahedra (six per cube)
//   mixed          an ellipsoid-like field in hexahedra, pyramids, tetrahedra and wedges
//   heart-healthy, heart-infarct   the left ventricle (tests/support/HeartModel.h): point
//                  arrays circumferential_strain (the scalars), radial_strain and depth
// Bad inputs: two-arrays (two point arrays, no scalars), cell-data (a cell array only),
//   bad-cell (a quadratic wedge), degenerate (a flat hexahedron), and files whose headers claim
//   far more than they hold: huge-mha (DimSize 100000^3), huge-vti (WholeExtent), huge-vtu
//   (NumberOfPoints), huge-vtk (legacy POINTS)
#include "UnstructuredGrids.h"
#include "VolumeFiles.h"

#include "hair/core/Error.h"

#include "ElementBlocks.h"
#include "HeartModel.h"
#include "ProlateShell.h"

#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLStructuredGridWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>

namespace
{
double blobs(const glm::dvec3& p)
{
  const glm::dvec3 centres[3] = {
    { -0.18, -0.1, 0.0 }, { 0.2, -0.05, 0.05 }, { 0.0, 0.22, -0.05 }
  };
  const double radii[3] = { 0.22, 0.18, 0.15 };
  double f = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const glm::dvec3 d = p - centres[i];
    f += std::exp(-glm::dot(d, d) / (radii[i] * radii[i]));
  }
  return f;
}

double sphereLike(const glm::dvec3& q)
{
  // Centred in the 3 x 3 x 3 block, wavy enough that no element holds a flat piece.
  const glm::dvec3 d = q - glm::dvec3(1.5);
  return 1.1 - glm::length(d) + 0.15 * std::sin(2.0 * q.x) * std::cos(1.7 * q.y);
}

/// Writes @p grid as .vtu (XML, binary) or .vtk (legacy, ASCII) by the extension.
int writeGrid(vtkUnstructuredGrid* grid, const std::string& out)
{
  if (out.size() > 4 && out.substr(out.size() - 4) == ".vtk")
  {
    vtkNew<vtkUnstructuredGridWriter> writer;
    writer->SetFileName(out.c_str());
    writer->SetInputData(grid);
    return writer->Write() != 0 ? 0 : 1;
  }
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(out.c_str());
  writer->SetInputData(grid);
  return writer->Write() != 0 ? 0 : 1;
}

int writeText(const std::string& out, const std::string& text)
{
  std::ofstream file(out, std::ios::binary);
  file << text;
  return file ? 0 : 1;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc != 3)
  {
    std::cerr << "usage: follicle_make_volume KIND OUT (the kinds: see make_volume.cxx)\n";
    return 2;
  }
  const std::string kind = argv[1];
  const std::string out = argv[2];
  try
  {
    if (kind == "blobs")
    {
      hair::RegularGrid grid;
      const int n = 48;
      grid.dims = { n, n, n };
      grid.origin = glm::dvec3(-0.5);
      grid.spacing = glm::dvec3(1.0 / (n - 1));
      grid.values.resize(static_cast<std::size_t>(n) * n * n);
      for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i)
            grid.values[grid.index(i, j, k)] = static_cast<float>(blobs(grid.point(i, j, k)));
      follicle::writeVolumeFile(grid, out);
    }
    else if (kind == "ventricle")
    {
      const int nl = 6;
      const int nm = 16;
      const int nt = 32;
      vtkNew<vtkStructuredGrid> grid;
      grid->SetDimensions(nl + 1, nm + 1, nt + 1);
      vtkNew<vtkPoints> points;
      vtkNew<vtkFloatArray> values;
      values->SetName("strain");
      for (int k = 0; k <= nt; ++k)
        for (int j = 0; j <= nm; ++j)
          for (int i = 0; i <= nl; ++i)
          {
            const glm::dvec3 p = follicle::test::prolateShellNode(i, j, k, nl, nm, nt).position;
            points->InsertNextPoint(p.x, p.y, p.z);
            values->InsertNextValue(static_cast<float>(follicle::test::wallBump(p)));
          }
      grid->SetPoints(points);
      grid->GetPointData()->SetScalars(values);
      vtkNew<vtkXMLStructuredGridWriter> writer;
      writer->SetFileName(out.c_str());
      writer->SetInputData(grid);
      return writer->Write() != 0 ? 0 : 1;
    }
    else if (kind == "triquadratic" || kind == "lagrange-tet" || kind == "mixed")
    {
      using follicle::test::elementBlock;
      const auto identity = [](const glm::dvec3& q) { return q; };
      const auto field = [](const glm::dvec3& q, std::size_t) { return sphereLike(q); };
      const hair::ElementMesh mesh = kind == "triquadratic"
        ? elementBlock(hair::CellType::TriquadraticHexahedron, 2, 3, 3, 3, identity, field)
        : kind == "lagrange-tet"
        ? elementBlock(hair::CellType::LagrangeTetrahedron, 3, 3, 3, 3, identity, field)
        : follicle::test::mixedBlock(4,
            4,
            identity,
            [](const glm::dvec3& q) {
              return 1.0 - glm::length((q - glm::dvec3(3.5, 2.0, 2.0)) / glm::dvec3(3.0, 1.6, 1.6));
            });
      return writeGrid(follicle::toUnstructuredGrid(mesh), out);
    }
    else if (kind == "heart-healthy" || kind == "heart-infarct")
    {
      std::vector<float> radial;
      std::vector<float> depth;
      const hair::ElementMesh mesh =
        follicle::test::heartMesh(kind == "heart-infarct", &radial, &depth);
      follicle::writeUnstructuredGrid(
        mesh, out, "circumferential_strain", { { "radial_strain", &radial }, { "depth", &depth } });
      return 0;
    }
    else if (kind == "two-arrays" || kind == "cell-data" || kind == "bad-cell" ||
      kind == "degenerate")
    {
      hair::ElementMesh mesh = follicle::test::elementBlock(
        hair::CellType::Hexahedron,
        1,
        2,
        2,
        2,
        [](const glm::dvec3& q) { return q; },
        [](const glm::dvec3& q, std::size_t) { return 1.0 - glm::length(q - glm::dvec3(1.0)); });
      if (kind == "degenerate")
      {
        // Cell 5's top face pushed onto its bottom: a flat hexahedron.
        const auto cell = mesh.cell(5);
        for (int c = 4; c < 8; ++c)
        {
          mesh.nodes[cell[static_cast<std::size_t>(c)]].z =
            mesh.nodes[cell[static_cast<std::size_t>(c - 4)]].z;
        }
      }
      const vtkSmartPointer<vtkUnstructuredGrid> grid = follicle::toUnstructuredGrid(mesh);
      if (kind == "two-arrays" || kind == "cell-data")
      {
        vtkNew<vtkFloatArray> other;
        other->SetName(kind == "two-arrays" ? "pressure" : "cell_strain");
        other->SetNumberOfTuples(
          kind == "two-arrays" ? grid->GetNumberOfPoints() : grid->GetNumberOfCells());
        other->Fill(0.5);
        const vtkSmartPointer<vtkDataArray> values = grid->GetPointData()->GetScalars();
        if (kind == "two-arrays")
        {
          grid->GetPointData()->SetScalars(nullptr);
          grid->GetPointData()->AddArray(values);
          grid->GetPointData()->AddArray(other);
        }
        else
        {
          grid->GetPointData()->RemoveArray("values");
          grid->GetCellData()->AddArray(other);
        }
      }
      if (kind == "bad-cell")
      {
        // A quadratic wedge (VTK type 26) over the first 15 nodes.
        vtkIdType ids[15];
        for (vtkIdType i = 0; i < 15; ++i)
        {
          ids[i] = i;
        }
        grid->InsertNextCell(26, 15, ids);
      }
      return writeGrid(grid, out);
    }
    else if (kind == "huge-mha")
    {
      return writeText(out,
        "ObjectType = Image\nNDims = 3\nBinaryData = True\nCompressedData = False\n"
        "DimSize = 100000 100000 100000\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"
        "0123456789abcdef");
    }
    else if (kind == "huge-vti")
    {
      return writeText(out,
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\">\n"
        "  <ImageData WholeExtent=\"0 99999 0 99999 0 99999\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
        "    <Piece Extent=\"0 99999 0 99999 0 99999\">\n"
        "      <PointData Scalars=\"v\"><DataArray type=\"Float32\" Name=\"v\" format=\"ascii\">0 1"
        "</DataArray></PointData>\n    </Piece>\n  </ImageData>\n</VTKFile>\n");
    }
    else if (kind == "huge-vtu")
    {
      return writeText(out,
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
        "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"900000000\" "
        "NumberOfCells=\"800000000\">\n"
        "      <Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0"
        "</DataArray></Points>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    }
    else if (kind == "huge-vtk")
    {
      return writeText(out,
        "# vtk DataFile Version 3.0\nclaims far more than it holds\nASCII\n"
        "DATASET UNSTRUCTURED_GRID\nPOINTS 2000000000 float\n0 0 0\n");
    }
    else if (kind == "flat" || kind == "empty")
    {
      vtkNew<vtkImageData> image;
      image->SetDimensions(16, 16, kind == "flat" ? 1 : 4);
      if (kind == "flat")
      {
        vtkNew<vtkFloatArray> values;
        values->SetNumberOfTuples(image->GetNumberOfPoints());
        for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
        {
          values->SetValue(i, static_cast<float>(i % 7));
        }
        image->GetPointData()->SetScalars(values);
      }
      vtkNew<vtkXMLImageDataWriter> writer;
      writer->SetFileName(out.c_str());
      writer->SetInputData(image);
      return writer->Write() != 0 ? 0 : 1;
    }
    else
    {
      std::cerr << "follicle_make_volume: unknown kind '" << kind << "'\n";
      return 2;
    }
  }
  catch (const hair::Error& e)
  {
    std::cerr << "follicle_make_volume: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
