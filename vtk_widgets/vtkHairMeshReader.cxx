#include "vtkHairMeshReader.h"

#include "FileExtension.h"
#include "MeshConversion.h"
#include "MeshFileChecks.h"
#include "VtkErrorCollector.h"

#include "hair/core/Error.h"
#include "hair/io/MeshIO.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>

vtkStandardNewMacro(vtkHairMeshReader);

namespace
{
/// The mesh in @p path as a checked soup (see the class description).
/// @throws hair::Error "<path>: <problem>".
hair::PolygonSoup readSoup(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    throw hair::Error(path + ": no such file");
  }
  if (!std::filesystem::is_regular_file(path, ec))
  {
    throw hair::Error(path + ": not a regular file");
  }

  const std::string extension = follicle::lowerExtension(path);
  hair::PolygonSoup soup;
  if (extension == ".off")
  {
    soup = hair::readOff(path);
  }
  else
  {
    vtkSmartPointer<vtkPolyData> polyData;
    if (extension == ".obj")
    {
      follicle::checkObj(path);
      polyData =
        follicle::runPolyDataReader(vtkSmartPointer<vtkOBJReader>::New().GetPointer(), path);
    }
    else if (extension == ".ply")
    {
      follicle::checkPly(path);
      polyData =
        follicle::runPolyDataReader(vtkSmartPointer<vtkPLYReader>::New().GetPointer(), path);
    }
    else if (extension == ".stl")
    {
      auto reader = vtkSmartPointer<vtkSTLReader>::New();
      reader->MergingOn();
      polyData = follicle::runPolyDataReader(reader.GetPointer(), path);
    }
    else if (extension == ".vtp")
    {
      polyData = follicle::runPolyDataReader(
        vtkSmartPointer<vtkXMLPolyDataReader>::New().GetPointer(), path);
    }
    else
    {
      throw hair::Error(path + ": unknown mesh format '" + extension +
        "' (expected .obj, .ply, .stl, .vtp or .off)");
    }
    soup = follicle::toPolygonSoup(polyData, path);
  }

  soup.source = path;
  if (soup.positions.empty())
  {
    throw hair::Error(path + ": no vertices");
  }
  if (soup.polygons.empty())
  {
    throw hair::Error(path + ": no polygons");
  }
  // VTK's readers do not check these; a bad index would crash whoever uses the mesh first.
  for (std::size_t v = 0; v < soup.positions.size(); ++v)
  {
    const glm::vec3& p = soup.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    {
      throw hair::Error(path + ": vertex " + std::to_string(v) + " is not finite");
    }
  }
  for (std::size_t f = 0; f < soup.polygons.size(); ++f)
  {
    for (std::uint32_t index : soup.polygons[f])
    {
      if (index >= soup.positions.size())
      {
        throw hair::Error(path + ": polygon " + std::to_string(f) + " refers to vertex " +
          std::to_string(index) + " of " + std::to_string(soup.positions.size()));
      }
    }
  }
  return soup;
}
} // namespace

vtkHairMeshReader::vtkHairMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkHairMeshReader::~vtkHairMeshReader()
{
  this->SetFileName(nullptr);
}

int vtkHairMeshReader::CanReadFile(const char* fileName)
{
  std::error_code ec;
  if (fileName == nullptr || !std::filesystem::is_regular_file(fileName, ec))
  {
    return 0;
  }
  const std::string extension = follicle::lowerExtension(fileName);
  if (extension == ".ply")
  {
    return vtkPLYReader::CanReadFile(fileName) != 0 ? 1 : 0;
  }
  if (extension == ".vtp")
  {
    vtkNew<vtkXMLPolyDataReader> xml;
    return xml->CanReadFile(fileName) != 0 ? 1 : 0;
  }
  return extension == ".obj" || extension == ".stl" || extension == ".off" ? 1 : 0;
}

int vtkHairMeshReader::RequestData(vtkInformation* /*request*/,
  vtkInformationVector** /*inputVector*/,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->ErrorMessage.clear();
  if (this->FileName == nullptr)
  {
    this->ErrorMessage = "no mesh file name given";
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  try
  {
    output->ShallowCopy(follicle::toPolyData(readSoup(this->FileName)));
  }
  catch (const hair::Error& error)
  {
    this->ErrorMessage = error.what();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  return 1;
}

void vtkHairMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName != nullptr ? this->FileName : "(none)") << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
