#include "MeshFiles.h"

#include "FileExtension.h"
#include "MeshConversion.h"
#include "VtkErrorCollector.h"
#include "vtkHairMeshReader.h"

#include "hair/core/Error.h"

#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>

namespace follicle
{
hair::PolygonSoup readMeshFile(const std::string& path)
{
  vtkNew<vtkHairMeshReader> reader;
  // The reader's own message says it all; keep VTK from printing it (and the executive's
  // "returned failure") on stderr as well.
  VtkErrorCollector errors;
  errors.observe(reader);
  errors.observe(reader->GetExecutive());
  reader->SetFileName(path.c_str());
  reader->Update();
  if (!reader->GetErrorMessage().empty())
  {
    throw hair::Error(reader->GetErrorMessage());
  }
  if (errors.failed())
  {
    throw hair::Error(path + ": " + errors.message());
  }
  hair::PolygonSoup soup = toPolygonSoup(reader->GetOutput(), path);
  soup.source = path;
  return soup;
}

std::vector<glm::vec3> readPointVectors(const std::string& path, const std::string& array)
{
  if (lowerExtension(path) != ".vtp")
  {
    throw hair::Error(path + ": point arrays (\"" + array + "\") are read from .vtp files only");
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  if (reader->CanReadFile(path.c_str()) == 0)
  {
    throw hair::Error(path + ": not a readable VTK XML poly data file");
  }
  const vtkSmartPointer<vtkPolyData> mesh = runPolyDataReader(reader.GetPointer(), path);
  vtkPointData* points = mesh->GetPointData();
  vtkDataArray* data = points->GetArray(array.c_str());
  if (data == nullptr)
  {
    std::string names;
    for (int i = 0; i < points->GetNumberOfArrays(); ++i)
    {
      const char* name = points->GetArrayName(i);
      names += (i > 0 ? ", " : "") + std::string(name != nullptr ? name : "(unnamed)");
    }
    throw hair::Error(path + ": no point array \"" + array +
      "\" (its point arrays: " + (names.empty() ? std::string("none") : names) + ")");
  }
  if (data->GetNumberOfComponents() != 3)
  {
    throw hair::Error(path + ": point array \"" + array + "\" has " +
      std::to_string(data->GetNumberOfComponents()) + " components, not 3");
  }
  std::vector<glm::vec3> vectors(static_cast<std::size_t>(data->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < data->GetNumberOfTuples(); ++i)
  {
    double v[3];
    data->GetTuple(i, v);
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    {
      throw hair::Error(
        path + ": point array \"" + array + "\" is not finite at point " + std::to_string(i));
    }
    vectors[static_cast<std::size_t>(i)] = glm::vec3(v[0], v[1], v[2]);
  }
  return vectors;
}
} // namespace follicle
