#pragma once
/**
 * @file VtkErrorCollector.h
 * @brief Turns the error events of VTK objects into one line for a hair::Error. Private to
 * vtkHairWidgets: its readers and writers observe the VTK objects they run with it
 * (runPolyDataReader: a poly data reader run so).
 */
#include "hair/core/Error.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkObject.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cctype>
#include <string>

namespace follicle
{
/// Collects the first error message reported by the objects it observes.
class VtkErrorCollector
{
public:
  void observe(vtkObject* object)
  {
    auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
    callback->SetClientData(this);
    callback->SetCallback(&VtkErrorCollector::onError);
    // Observing the event also keeps VTK from printing it: the message ends up in our
    // exception instead of on stderr.
    object->AddObserver(vtkCommand::ErrorEvent, callback);
  }
  bool failed() const { return failed_; }
  const std::string& message() const { return message_; }

private:
  static void onError(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<VtkErrorCollector*>(clientData);
    if (self->failed_)
    {
      return;
    }
    self->failed_ = true;
    const char* text = static_cast<const char*>(callData);
    self->message_ = text != nullptr ? text : "unknown VTK error";
    // VTK's messages end in newlines and start with the file and line of the macro; keep it
    // on one line for the user.
    while (!self->message_.empty() &&
      std::isspace(static_cast<unsigned char>(self->message_.back())) != 0)
    {
      self->message_.pop_back();
    }
    std::replace(self->message_.begin(), self->message_.end(), '\n', ' ');
  }

  bool failed_ = false;
  std::string message_;
};

/**
 * Runs @p reader (a VTK poly data reader) on @p path and returns a shallow copy of its output.
 * @throws hair::Error "<path>: <the reader's or its executive's first error>", or for no output.
 */
template<typename Reader>
vtkSmartPointer<vtkPolyData> runPolyDataReader(Reader* reader, const std::string& path)
{
  VtkErrorCollector errors;
  errors.observe(reader);
  // The executive reports "Algorithm ... returned failure" on itself, not on the reader.
  errors.observe(reader->GetExecutive());
  reader->SetFileName(path.c_str());
  reader->Update();
  if (errors.failed())
  {
    throw hair::Error(path + ": " + errors.message());
  }
  vtkPolyData* output = reader->GetOutput();
  if (!output)
  {
    throw hair::Error(path + ": reader produced no output");
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(output);
  return copy;
}
} // namespace follicle
