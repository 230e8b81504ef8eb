#include "MeshFiles.h"

#include "MeshConversion.h"
#include "VtkErrorCollector.h"
#include "vtkHairMeshReader.h"

#include "hair/core/Error.h"

#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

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
} // namespace follicle
