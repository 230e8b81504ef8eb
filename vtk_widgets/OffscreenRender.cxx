#include "OffscreenRender.h"

#include "hair/core/Error.h"

#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>

namespace follicle
{
void requireDisplay(const std::string& what)
{
  // VTK aborts the process when it cannot open a display; fail politely instead.
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
  {
    throw hair::Error(what + " needs an X display (VTK 9.1 on Debian has no EGL/OSMesa): " +
      "run under xvfb-run -a -s \"-screen 0 1280x1024x24\"");
  }
}

void setUpOffscreen(vtkRenderWindow* window, int width, int height)
{
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
}

vtkSmartPointer<vtkRenderWindow> makeOffscreenWindow(int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  setUpOffscreen(window, width, height);
  return window;
}

vtkSmartPointer<vtkImageData> captureImage(vtkRenderWindow* window)
{
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}
} // namespace follicle
