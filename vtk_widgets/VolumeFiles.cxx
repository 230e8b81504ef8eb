#include "VolumeFiles.h"

#include "UnstructuredGrids.h"
#include "vtkHairVolumeReader.h"

#include "FileExtension.h"
#include "VtkErrorCollector.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"
#include "hair/iso/VolumeFile.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMetaImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataWriter.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <new>
#include <system_error>

namespace follicle
{
namespace
{

std::vector<float> readValues(vtkDataArray* array)
{
  std::vector<float> values(static_cast<std::size_t>(array->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    values[static_cast<std::size_t>(i)] = static_cast<float>(array->GetComponent(i, 0));
  }
  return values;
}

void checkDims(const int dims[3], const std::string& source)
{
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    throw hair::Error(source + ": is " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
      " x " + std::to_string(dims[2]) +
      " points, not a 3D volume (an isosurface needs at least 2 points along each axis)");
  }
}

hair::HexMesh hexesOf(const int dims[3], std::vector<glm::dvec3> points, std::vector<float> values)
{
  hair::HexMesh mesh = hair::structuredGridToHexMesh(
    { dims[0], dims[1], dims[2] }, std::move(points), std::move(values));
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  for (const glm::dvec3& p : mesh.nodes)
  {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  hair::mergeCoincidentNodes(mesh, 1e-9 * std::max(1e-300, glm::length(hi - lo)));
  return mesh;
}
} // namespace

hair::Volume toVolume(vtkDataSet* data, const std::string& source, const std::string& array)
{
  hair::Volume volume;
  volume.source = source;
  if (auto* image = vtkImageData::SafeDownCast(data))
  {
    int dims[3];
    image->GetDimensions(dims);
    checkDims(dims, source);
    std::vector<float> values = readValues(pointField(image, source, array));
    vtkMatrix3x3* direction = image->GetDirectionMatrix();
    bool identity = true;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        identity = identity && direction->GetElement(r, c) == (r == c ? 1.0 : 0.0);
      }
    }
    if (identity)
    {
      hair::RegularGrid grid;
      grid.dims = { dims[0], dims[1], dims[2] };
      double origin[3];
      double spacing[3];
      int extent[6];
      image->GetOrigin(origin);
      image->GetSpacing(spacing);
      image->GetExtent(extent);
      for (int a = 0; a < 3; ++a)
      {
        grid.spacing[a] = spacing[a];
        grid.origin[a] = origin[a] + extent[2 * static_cast<std::size_t>(a)] * spacing[a];
      }
      grid.values = std::move(values);
      hair::validateField(grid, source);
      volume.grid = std::move(grid);
      return volume;
    }
    std::vector<glm::dvec3> points(static_cast<std::size_t>(image->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
    {
      double p[3];
      image->GetPoint(i, p);
      points[static_cast<std::size_t>(i)] = glm::dvec3(p[0], p[1], p[2]);
    }
    volume.hexes = hexesOf(dims, std::move(points), std::move(values));
  }
  else if (auto* structured = vtkStructuredGrid::SafeDownCast(data))
  {
    int dims[3];
    structured->GetDimensions(dims);
    checkDims(dims, source);
    std::vector<float> values = readValues(pointField(structured, source, array));
    std::vector<glm::dvec3> points(static_cast<std::size_t>(structured->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < structured->GetNumberOfPoints(); ++i)
    {
      double p[3];
      structured->GetPoint(i, p);
      points[static_cast<std::size_t>(i)] = glm::dvec3(p[0], p[1], p[2]);
    }
    volume.hexes = hexesOf(dims, std::move(points), std::move(values));
  }
  else if (auto* unstructured = vtkUnstructuredGrid::SafeDownCast(data))
  {
    volume.elements = toElementMesh(unstructured, source, array);
    return volume;
  }
  else
  {
    throw hair::Error(source + ": is neither image data nor a structured or unstructured grid");
  }
  hair::validateField(*volume.hexes, source);
  return volume;
}

hair::Volume readVolumeFile(const std::string& path, const std::string& array)
{
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
  {
    throw hair::Error(path + ": no such file");
  }
  const std::string extension = lowerExtension(path);
  if (extension != ".vti" && extension != ".mha" && extension != ".mhd" && extension != ".vts" &&
    extension != ".vtu" && extension != ".vtk")
  {
    throw hair::Error(path + ": unknown volume format '" + extension +
      "' (Follicle reads .vti, .mha, .mhd, .vts, .vtu and .vtk)");
  }
  // Before any reader allocates what the header claims.
  hair::checkVolumeFile(path);
  if (extension == ".vtu" || extension == ".vtk")
  {
    return readUnstructuredVolume(path, array);
  }
  vtkNew<vtkHairVolumeReader> reader;
  // The reader's own message says it all; keep VTK from printing it (and the executive's
  // "returned failure") on stderr as well.
  VtkErrorCollector errors;
  errors.observe(reader);
  errors.observe(reader->GetExecutive());
  reader->SetFileName(path.c_str());
  try
  {
    reader->Update();
  }
  catch (const std::bad_alloc&)
  {
    throw hair::Error(path + ": too large to read into this machine's memory");
  }
  if (!reader->GetErrorMessage().empty())
  {
    throw hair::Error(reader->GetErrorMessage());
  }
  if (errors.failed())
  {
    throw hair::Error(path + ": cannot read: " + errors.message());
  }
  return toVolume(vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0)), path, array);
}

vtkSmartPointer<vtkImageData> toImageData(const hair::RegularGrid& grid)
{
  hair::validateField(grid, "regular grid");
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(grid.dims[0], grid.dims[1], grid.dims[2]);
  image->SetOrigin(grid.origin.x, grid.origin.y, grid.origin.z);
  image->SetSpacing(grid.spacing.x, grid.spacing.y, grid.spacing.z);
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName("values");
  values->SetNumberOfTuples(static_cast<vtkIdType>(grid.values.size()));
  std::copy(grid.values.begin(), grid.values.end(), values->GetPointer(0));
  image->GetPointData()->SetScalars(values);
  return image;
}

void writeVolumeFile(const hair::RegularGrid& grid, const std::string& path)
{
  const std::string extension = lowerExtension(path);
  const vtkSmartPointer<vtkImageData> image = toImageData(grid);
  if (extension == ".vti")
  {
    const std::filesystem::path temporary = hair::temporarySiblingPath(path);
    auto writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
    writer->SetFileName(temporary.string().c_str());
    writer->SetInputData(image);
    writer->SetDataModeToBinary();
    VtkErrorCollector errors;
    errors.observe(writer);
    if (writer->Write() == 0 || errors.failed())
    {
      std::filesystem::remove(temporary);
      throw hair::Error(path + ": cannot write the volume");
    }
    hair::replaceWithTemporary(temporary, path);
  }
  else if (extension == ".mha")
  {
    // MetaImage writes beside the file name it is given; no temporary name keeps the extension
    // that picks the single-file format, so it is written in place.
    auto writer = vtkSmartPointer<vtkMetaImageWriter>::New();
    writer->SetFileName(path.c_str());
    writer->SetCompression(false);
    writer->SetInputData(image);
    VtkErrorCollector errors;
    errors.observe(writer);
    writer->Write();
    if (errors.failed() || !std::filesystem::exists(path))
    {
      throw hair::Error(path + ": cannot write the volume");
    }
  }
  else
  {
    throw hair::Error(path + ": unknown volume format '" + extension + "' (write .vti or .mha)");
  }
}
} // namespace follicle
