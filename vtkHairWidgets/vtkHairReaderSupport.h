#pragma once
/**
 * @file vtkHairReaderSupport.h
 * @brief What Follicle's VTK-based readers share: an observer that turns VTK's error events
 * into one line for a hair::Error, and the lower-case extension that picks a reader.
 * Internal to vtkHairWidgets (included by the .cxx files only).
 */
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace follicle::readers
{
/// Collects the first error message reported by the objects it observes.
class ErrorCollector
{
public:
  void observe(vtkObject* object)
  {
    auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
    callback->SetClientData(this);
    callback->SetCallback(&ErrorCollector::onError);
    // Observing the event also keeps VTK from printing it: the message ends up in our
    // exception instead of on stderr.
    object->AddObserver(vtkCommand::ErrorEvent, callback);
  }
  bool failed() const { return failed_; }
  const std::string& message() const { return message_; }

private:
  static void onError(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorCollector*>(clientData);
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

/// The extension of @p path in lower case, with its dot (".vtp"), or empty.
inline std::string lowerExtension(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(),
    extension.end(),
    extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}
} // namespace follicle::readers
