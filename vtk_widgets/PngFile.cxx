#include "PngFile.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <system_error>

namespace follicle
{
void writePngAtomically(vtkImageData* image, const std::string& pngPath)
{
  const std::filesystem::path temporary = hair::temporarySiblingPath(pngPath);
  bool failed = false;
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetClientData(&failed);
  callback->SetCallback([](vtkObject*, unsigned long, void* clientData, void*)
    { *static_cast<bool*>(clientData) = true; });
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->AddObserver(vtkCommand::ErrorEvent, callback);
  writer->SetInputData(image);
  writer->SetFileName(temporary.c_str());
  writer->Write();
  std::error_code ec;
  if (failed || writer->GetErrorCode() != 0 || !std::filesystem::exists(temporary, ec))
  {
    std::filesystem::remove(temporary, ec);
    throw hair::Error(pngPath + ": cannot write the PNG");
  }
  hair::replaceWithTemporary(temporary, pngPath);
}
} // namespace follicle
