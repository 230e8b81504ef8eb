#pragma once
/**
 * @file SmallLineWidthWindow.h
 * @brief A render window that reports a maximum hardware line width of 1 pixel, as many
 * core-profile drivers do, so that tests take VTK 9.1's wide-line path (a geometry shader that
 * turns each segment into a quad) at ordinary widths. llvmpipe itself draws lines up to 255
 * pixels wide, where VTK never inserts the geometry shader.
 *
 * VTK decides in vtkOpenGLPolyDataMapper::HaveWideLines by comparing the property's line width
 * with vtkOpenGLRenderWindow::GetMaximumHardwareLineWidth(), which is virtual: overriding it
 * gives exactly the shader pipeline such a driver gets.
 */
#include <vtkObjectFactory.h>
#include <vtkVersionMacros.h>
#include <vtkXOpenGLRenderWindow.h>
// Xlib's macros (None, Bool, Status, ...) break GoogleTest and other headers included later.
#undef None
#undef Bool
#undef Status
#undef True
#undef False
#undef Success
#undef Always

class vtkFollicleSmallLineWidthWindow : public vtkXOpenGLRenderWindow
{
public:
  static vtkFollicleSmallLineWidthWindow* New()
  {
    // What vtkStandardNewMacro expands to, inline: this class lives in a header.
    auto* window = new vtkFollicleSmallLineWidthWindow;
    window->InitializeObjectBase();
    return window;
  }
  // clang-format off
  vtkTypeMacro(vtkFollicleSmallLineWidthWindow, vtkXOpenGLRenderWindow)
    // clang-format on
    float GetMaximumHardwareLineWidth() override
  {
    return 1.0f;
  }

protected:
  vtkFollicleSmallLineWidthWindow() = default;
  ~vtkFollicleSmallLineWidthWindow() override = default;
};

namespace follicle::test
{
/// Makes vtkRenderWindow::New() return a vtkFollicleSmallLineWidthWindow in this process.
class SmallLineWidthFactory : public vtkObjectFactory
{
public:
  static SmallLineWidthFactory* New()
  {
    auto* factory = new SmallLineWidthFactory;
    factory->InitializeObjectBase();
    return factory;
  }
  // clang-format off
  vtkTypeMacro(SmallLineWidthFactory, vtkObjectFactory)
    // clang-format on
    const char* GetVTKSourceVersion() override
  {
    return VTK_SOURCE_VERSION;
  }
  const char* GetDescription() override { return "Follicle tests: 1-pixel line width driver"; }

protected:
  SmallLineWidthFactory()
  {
    this->RegisterOverride("vtkRenderWindow",
      "vtkFollicleSmallLineWidthWindow",
      "render window with a 1-pixel maximum line width",
      1,
      []() -> vtkObject* { return vtkFollicleSmallLineWidthWindow::New(); });
  }
};

/// From now on, every vtkRenderWindow::New() in this process emulates a 1-pixel line driver.
inline void emulateSmallMaximumLineWidth()
{
  // The OpenGL module's factory registered its window first and would win: switch it off.
  vtkObjectFactory::SetAllEnableFlags(0, "vtkRenderWindow");
  vtkSmartPointer<SmallLineWidthFactory> factory = vtkSmartPointer<SmallLineWidthFactory>::New();
  vtkObjectFactory::RegisterFactory(factory);
}
} // namespace follicle::test
