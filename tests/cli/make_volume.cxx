// follicle_make_volume KIND OUT: writes a small scalar volume that the isosurface tests read.
//   blobs      three metaballs in [-0.5, 0.5]^3 (48^3, .vti or .mha); inside above 0.5
//   ventricle  a thick ellipsoidal shell in prolate spheroidal coordinates as a curvilinear
//              grid (.vts), its θ seam duplicated, with a smooth bump in the wall; iso 0.5
//   flat       a 2D image (16 x 16 x 1), which is no volume
//   empty      a 3D image without point data
#include "VolumeFiles.h"

#include "hair/core/Error.h"

#include "ProlateShell.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLStructuredGridWriter.h>

#include <glm/geometric.hpp>

#include <cmath>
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
} // namespace

int main(int argc, char** argv)
{
  if (argc != 3)
  {
    std::cerr << "usage: follicle_make_volume blobs|ventricle|flat|empty OUT\n";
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
