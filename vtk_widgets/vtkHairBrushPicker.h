#pragma once
/**
 * @class vtkHairBrushPicker
 * @brief Where the ray through a pixel meets the groomed surface: face, barycentrics, point and
 * normal in the surface's own (model) coordinates.
 *
 * A vtkCellPicker restricted to the surface actor, with a vtkStaticCellLocator over the
 * surface so that a pick costs tens of microseconds on a 75,000-face bunny rather than a
 * walk over every cell. The surface's cell ids are the mesh's face indices (toPolyData keeps
 * the order). Strands and helpers are never picked.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkObject.h>
#include <vtkSmartPointer.h>

class vtkActor;
class vtkCellPicker;
class vtkRenderer;
class vtkStaticCellLocator;

class VTKHAIRWIDGETS_EXPORT vtkHairBrushPicker : public vtkObject
{
public:
  static vtkHairBrushPicker* New();
  // clang-format off
  vtkTypeMacro(vtkHairBrushPicker, vtkObject)
    // clang-format on
    void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The actor showing the surface (its mapper's input must be a vtkPolyData of triangles).
  void SetSurface(vtkActor* surface);

  /// Picks at display pixel (x, y), origin at the bottom left. True when the surface was hit.
  bool Pick(double x, double y, vtkRenderer* renderer);

  /// Results of the last successful pick.
  long long GetFaceId() const { return this->FaceId; }
  const double* GetBarycentric() const { return this->Barycentric; }
  const double* GetPosition() const { return this->Position; }
  const double* GetNormal() const { return this->Normal; }

protected:
  vtkHairBrushPicker();
  ~vtkHairBrushPicker() override;

private:
  vtkHairBrushPicker(const vtkHairBrushPicker&) = delete;
  void operator=(const vtkHairBrushPicker&) = delete;

  vtkSmartPointer<vtkCellPicker> Picker;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  vtkActor* Surface = nullptr; // held by the picker's pick list
  long long FaceId = -1;
  double Barycentric[3] = { 0, 0, 0 };
  double Position[3] = { 0, 0, 0 };
  double Normal[3] = { 0, 0, 1 };
};
