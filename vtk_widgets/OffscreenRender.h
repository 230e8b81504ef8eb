#pragma once
/**
 * @file OffscreenRender.h
 * @brief Rendering to an image instead of a screen: the display check, the window set-up and
 * the capture, the same for every off-screen render of Follicle (groom, heat map, plots, tests
 * and benchmarks).
 *
 * Debian's VTK 9.1 is built for X only: even off-screen rendering needs an X server, so run
 * under `xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"` where there is no display.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;
class vtkRenderWindow;

namespace follicle
{
/**
 * Throws unless an X display is set (DISPLAY): without one VTK aborts the process rather than
 * failing.
 * @throws hair::Error "<what> needs an X display (...): run under xvfb-run ...".
 */
VTKHAIRWIDGETS_EXPORT void requireDisplay(const std::string& what = "rendering");

/// Sets @p window up to render to an image of @p width × @p height: off-screen, and without
/// multisampling, so that edge pixels do not depend on the driver and image tests are stable.
VTKHAIRWIDGETS_EXPORT void setUpOffscreen(vtkRenderWindow* window, int width, int height);

/// A new render window, set up by setUpOffscreen().
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkRenderWindow> makeOffscreenWindow(int width, int height);

/**
 * Renders @p window once and returns a copy of its back buffer as RGB, rows bottom-up.
 * @p window should be set up by setUpOffscreen(), so pixels are stable for tests.
 */
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkImageData> captureImage(vtkRenderWindow* window);
} // namespace follicle
