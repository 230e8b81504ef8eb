#include "StrandFiles.h"

#include "FileExtension.h"
#include "VtkErrorCollector.h"
#include "vtkHairStrandSource.h"
#include "vtkHairStrandWriter.h"

#include "hair/core/Error.h"
#include "hair/io/StrandIO.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <system_error>

namespace follicle
{
void writeStrandsVtp(const hair::Groom& groom, const std::string& path)
{
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  source->StrandAttributesOn();
  // A groom the source refuses (tiles whose node arrays do not match) is not written at all:
  // the source runs first, so the file is only touched with its whole output.
  VtkErrorCollector sourceErrors;
  sourceErrors.observe(source);
  sourceErrors.observe(source->GetExecutive());
  source->Update();
  if (sourceErrors.failed())
  {
    throw hair::Error(path + ": cannot write the strands: " + sourceErrors.message());
  }
  vtkNew<vtkHairStrandWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(path.c_str());
  // The writer's own message says it all; keep VTK from printing it on stderr as well.
  VtkErrorCollector writerErrors;
  writerErrors.observe(writer);
  writerErrors.observe(writer->GetExecutive());
  writer->Write();
  if (!writer->GetErrorMessage().empty())
  {
    throw hair::Error(writer->GetErrorMessage());
  }
  if (writerErrors.failed())
  {
    throw hair::Error(path + ": cannot write the strands: " + writerErrors.message());
  }
}

hair::Groom readStrandsVtp(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    throw hair::Error(path + ": no such file");
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    throw hair::Error(path + ": not a VTK XML PolyData file");
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  vtkCellArray* lines = data ? data->GetLines() : nullptr;
  if (!lines || lines->GetNumberOfCells() == 0)
  {
    throw hair::Error(path + ": the file holds no polylines");
  }
  const vtkIdType strands = lines->GetNumberOfCells();
  const vtkIdType n = lines->GetCellSize(0);
  if (n < 1)
  {
    throw hair::Error(path + ": empty polyline");
  }
  std::vector<glm::vec3> nodes;
  nodes.reserve(static_cast<std::size_t>(strands * n));
  std::vector<glm::vec3> colours(static_cast<std::size_t>(strands), glm::vec3(0.5f));
  vtkDataArray* strandColours = data->GetCellData()->GetArray(strand_arrays::kStrandColour);
  vtkDataArray* pointColours = data->GetPointData()->GetArray(strand_arrays::kColour);
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (vtkIdType s = 0; s < strands; ++s)
  {
    lines->GetCellAtId(s, npts, pts);
    if (npts != n)
    {
      throw hair::Error(path + ": polyline " + std::to_string(s) + " has " + std::to_string(npts) +
        " points, polyline 0 has " + std::to_string(n) +
        "; only strands of one node count can be read");
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      data->GetPoint(pts[i], p);
      nodes.emplace_back(
        static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
    }
    if (strandColours && strandColours->GetNumberOfComponents() == 3)
    {
      const double* c = strandColours->GetTuple3(s);
      colours[static_cast<std::size_t>(s)] = glm::vec3(c[0], c[1], c[2]);
    }
    else if (pointColours && pointColours->GetNumberOfComponents() >= 3)
    {
      const double* c = pointColours->GetTuple3(pts[0]);
      const double scale = pointColours->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : 1.0;
      colours[static_cast<std::size_t>(s)] = glm::vec3(c[0] * scale, c[1] * scale, c[2] * scale);
    }
  }
  hair::Groom groom =
    hair::makeImportedGroom(static_cast<int>(n), std::move(nodes), std::move(colours));
  hair::StrandTile& tile = groom.tile(0);
  if (vtkDataArray* lengths = data->GetCellData()->GetArray(strand_arrays::kLength))
  {
    for (vtkIdType s = 0; s < strands && s < lengths->GetNumberOfTuples(); ++s)
    {
      tile.lengths[static_cast<std::size_t>(s)] = static_cast<float>(lengths->GetTuple1(s));
    }
  }
  if (vtkDataArray* texels = data->GetCellData()->GetArray(strand_arrays::kTexel))
  {
    for (vtkIdType s = 0; s < strands && s < texels->GetNumberOfTuples(); ++s)
    {
      tile.texels[static_cast<std::size_t>(s)] = static_cast<std::uint32_t>(texels->GetTuple1(s));
    }
  }
  return groom;
}

hair::Groom readStrandFile(const std::string& path)
{
  const std::string ext = lowerExtension(path);
  if (ext == ".vtp")
  {
    return readStrandsVtp(path);
  }
  if (ext == ".hair")
  {
    return hair::readCyHair(path);
  }
  throw hair::Error(path + ": unknown strand format '" + ext + "' (expected .vtp or .hair)");
}

void writeStrandFile(const hair::Groom& groom, const std::string& path, float width)
{
  const std::string ext = lowerExtension(path);
  hair::StrandWriteOptions options;
  options.rootWidth = width;
  options.tipWidth = width;
  if (ext == ".vtp")
  {
    writeStrandsVtp(groom, path);
  }
  else if (ext == ".hair")
  {
    hair::writeCyHair(groom, path, options);
  }
  else if (ext == ".obj")
  {
    hair::writeObjPolylines(groom, path);
  }
  else if (ext == ".usda")
  {
    hair::writeUsda(groom, path, options);
  }
  else
  {
    throw hair::Error(
      path + ": unknown strand format '" + ext + "' (expected .vtp, .hair, .obj or .usda)");
  }
}
} // namespace follicle
