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
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <optional>
#include <system_error>

namespace follicle
{
namespace
{
/// @p groom with every node in @p up's frame (a copy only when it changes anything).
hair::Groom inExportFrame(const hair::Groom& groom, hair::UpAxis up)
{
  hair::Groom turned = groom;
  for (std::size_t t = 0; t < turned.tileCount(); ++t)
  {
    for (glm::vec3& p : turned.tile(t).nodes)
    {
      p = hair::toExportFrame(p, up);
    }
  }
  return turned;
}

void addFieldString(vtkPolyData* data, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  data->GetFieldData()->AddArray(array);
}

std::optional<std::string> fieldString(vtkPolyData* data, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  if (!array || array->GetNumberOfValues() < 1)
  {
    return std::nullopt;
  }
  return array->GetValue(0);
}
} // namespace

const char* strandWriteExtensions()
{
  return ".vtp .hair .obj .usda";
}

const char* strandReadExtensions()
{
  return ".vtp .hair .obj .usda .data";
}

void checkStrandWritePath(const std::string& path)
{
  const std::string ext = lowerExtension(path);
  if (ext != ".vtp" && ext != ".hair" && ext != ".obj" && ext != ".usda")
  {
    throw hair::Error(
      path + ": unknown strand format '" + ext + "' (known: " + strandWriteExtensions() + ")");
  }
}

void writeStrandsVtp(const hair::Groom& grown,
  const std::string& path,
  const hair::StrandWriteOptions& options)
{
  std::optional<hair::Groom> smoothed;
  const hair::Groom& groom = hair::polylinesToWrite(grown, options, smoothed);
  std::optional<hair::Groom> turned;
  if (options.up != hair::UpAxis::Y)
  {
    turned = inExportFrame(groom, options.up);
  }
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(turned ? &*turned : &groom);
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
  vtkNew<vtkPolyData> data;
  data->ShallowCopy(source->GetOutput());
  // Widths per point: the source's points are the groom's nodes, strand by strand.
  const std::vector<float> nodeWidths = hair::strandNodeWidths(groom, options);
  if (static_cast<vtkIdType>(nodeWidths.size()) != data->GetNumberOfPoints())
  {
    throw hair::Error(path +
      ": cannot write the strands: " + std::to_string(data->GetNumberOfPoints()) + " points for " +
      std::to_string(nodeWidths.size()) + " node widths");
  }
  vtkNew<vtkFloatArray> widths;
  widths->SetName(strand_arrays::kWidth);
  widths->SetNumberOfValues(data->GetNumberOfPoints());
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    widths->SetValue(i, nodeWidths[static_cast<std::size_t>(i)]);
  }
  data->GetPointData()->AddArray(widths);
  addFieldString(data, strand_arrays::kUnits, hair::lengthUnitName(options.units));
  addFieldString(data, strand_arrays::kUpAxis, options.up == hair::UpAxis::Z ? "z" : "y");

  vtkNew<vtkHairStrandWriter> writer;
  writer->SetInputData(data);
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

hair::StrandData readStrandsVtp(const std::string& path)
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
  VtkErrorCollector readerErrors;
  readerErrors.observe(reader);
  readerErrors.observe(reader->GetExecutive());
  reader->Update();
  if (readerErrors.failed())
  {
    throw hair::Error(path + ": cannot read the file: " + readerErrors.message());
  }
  vtkPolyData* data = reader->GetOutput();
  vtkCellArray* lines = data ? data->GetLines() : nullptr;
  if (!lines || lines->GetNumberOfCells() == 0)
  {
    throw hair::Error(path + ": the file holds no polylines");
  }
  const vtkIdType strands = lines->GetNumberOfCells();
  std::vector<std::size_t> counts;
  std::vector<glm::vec3> points;
  std::vector<float> widthValues;
  std::vector<glm::vec3> colours(static_cast<std::size_t>(strands), glm::vec3(0.5f));
  vtkDataArray* strandColours = data->GetCellData()->GetArray(strand_arrays::kStrandColour);
  vtkDataArray* pointColours = data->GetPointData()->GetArray(strand_arrays::kColour);
  vtkDataArray* widths = data->GetPointData()->GetArray(strand_arrays::kWidth);
  if (widths && widths->GetNumberOfComponents() != 1)
  {
    widths = nullptr;
  }
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (vtkIdType s = 0; s < strands; ++s)
  {
    lines->GetCellAtId(s, npts, pts);
    counts.push_back(static_cast<std::size_t>(npts));
    for (vtkIdType i = 0; i < npts; ++i)
    {
      double p[3];
      data->GetPoint(pts[i], p);
      points.emplace_back(
        static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
      if (widths)
      {
        widthValues.push_back(static_cast<float>(widths->GetTuple1(pts[i])));
      }
    }
    if (strandColours && strandColours->GetNumberOfComponents() == 3)
    {
      const double* c = strandColours->GetTuple3(s);
      colours[static_cast<std::size_t>(s)] = glm::vec3(c[0], c[1], c[2]);
    }
    else if (pointColours && pointColours->GetNumberOfComponents() >= 3 && npts > 0)
    {
      const double* c = pointColours->GetTuple3(pts[0]);
      const double scale = pointColours->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : 1.0;
      colours[static_cast<std::size_t>(s)] = glm::vec3(c[0] * scale, c[1] * scale, c[2] * scale);
    }
  }
  const bool hasColours = strandColours || pointColours;
  hair::StrandData result =
    hair::importPolylines(path, counts, points, std::move(colours), widthValues);
  result.hasColours = hasColours;
  if (result.droppedStrands > 0)
  {
    return result; // per-strand arrays no longer line up with the strands kept
  }
  hair::StrandTile& tile = result.groom.tile(0);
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
  vtkDataArray* uvs = data->GetCellData()->GetArray(strand_arrays::kRootUv);
  if (uvs && uvs->GetNumberOfComponents() == 2 && uvs->GetNumberOfTuples() == strands)
  {
    tile.rootUvs.resize(static_cast<std::size_t>(strands));
    for (vtkIdType s = 0; s < strands; ++s)
    {
      const double* uv = uvs->GetTuple2(s);
      tile.rootUvs[static_cast<std::size_t>(s)] = glm::vec2(uv[0], uv[1]);
    }
    result.hasRootUvs = true;
  }
  if (const auto units = fieldString(data, strand_arrays::kUnits))
  {
    result.units = hair::parseLengthUnit(*units);
  }
  if (const auto up = fieldString(data, strand_arrays::kUpAxis))
  {
    result.up = *up == "z" ? std::optional(hair::UpAxis::Z)
      : *up == "y"         ? std::optional(hair::UpAxis::Y)
                           : std::nullopt;
  }
  return result;
}

hair::StrandData readStrandFile(const std::string& path)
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
  if (ext == ".obj")
  {
    return hair::readObjPolylines(path);
  }
  if (ext == ".usda")
  {
    return hair::readUsda(path);
  }
  if (ext == ".data")
  {
    return hair::readHairSalonData(path);
  }
  throw hair::Error(
    path + ": unknown strand format '" + ext + "' (known: " + strandReadExtensions() + ")");
}

void writeStrandFile(const hair::Groom& groom,
  const std::string& path,
  const hair::StrandWriteOptions& options)
{
  checkStrandWritePath(path);
  const std::string ext = lowerExtension(path);
  if (ext == ".vtp")
  {
    writeStrandsVtp(groom, path, options);
  }
  else if (ext == ".hair")
  {
    hair::writeCyHair(groom, path, options);
  }
  else if (ext == ".obj")
  {
    hair::writeObjPolylines(groom, path, options);
  }
  else
  {
    hair::writeUsda(groom, path, options);
  }
}
} // namespace follicle
