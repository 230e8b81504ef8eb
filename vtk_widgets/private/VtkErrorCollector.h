#pragma once
/**
 * @file VtkErrorCollector.h
 * @brief Turns the error events of VTK objects into one line for a hair::Error. Private to
 * vtkHairWidgets: its readers and writers observe the VTK objects they run with it.
 */
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkObject.h>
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
} // namespace follicle
