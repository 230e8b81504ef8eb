#pragma once
/**
 * @file OffscreenRender.h
 * @brief Rendering to an image instead of a screen: the window and its capture.
 *
 * Debian's VTK 9.1 is built for X only: even off-screen rendering needs an X server, so run
 * under `xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"` where there is no display.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkSmartPointer.h>

class vtkImageData;
class vtkRenderWindow;

namespace follicle
{
/**
 * Renders @p window once and returns a copy of its back buffer as RGB, rows bottom-up.
 * @p window should be off-screen with multisampling off, so pixels are stable for tests.
 */
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkImageData> captureImage(vtkRenderWindow* window);
} // namespace follicle
