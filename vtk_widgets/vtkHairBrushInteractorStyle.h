#pragma once
/**
 * @class vtkHairBrushInteractorStyle
 * @brief Camera controls that never fight painting: the left button paints while painting is
 * on, the camera has buttons of its own.
 *
 * - left drag: a brush stroke when PaintingEnabled (StrokeStartEvent, StrokeMoveEvent,
 *   StrokeEndEvent), else rotate;
 * - Alt + left drag, or right drag: rotate; middle drag, or Shift + right drag: pan;
 * - wheel: zoom;
 * - mouse motion without a button: HoverEvent (to move the brush circle).
 * The events carry the display position, int[2], origin at the bottom left.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>

class VTKHAIRWIDGETS_EXPORT vtkHairBrushInteractorStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkHairBrushInteractorStyle* New();
  // clang-format off
  vtkTypeMacro(vtkHairBrushInteractorStyle, vtkInteractorStyleTrackballCamera)
    // clang-format on
    void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Events
  {
    StrokeStartEvent = vtkCommand::UserEvent + 101,
    StrokeMoveEvent,
    StrokeEndEvent,
    HoverEvent
  };

  vtkSetMacro(PaintingEnabled, bool);
  vtkGetMacro(PaintingEnabled, bool);
  vtkBooleanMacro(PaintingEnabled, bool);
  bool IsPainting() const { return this->Painting; }

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnRightButtonDown() override;
  void OnRightButtonUp() override;
  void OnMouseMove() override;

protected:
  vtkHairBrushInteractorStyle() = default;
  ~vtkHairBrushInteractorStyle() override = default;

private:
  vtkHairBrushInteractorStyle(const vtkHairBrushInteractorStyle&) = delete;
  void operator=(const vtkHairBrushInteractorStyle&) = delete;
  void Emit(unsigned long event);

  bool PaintingEnabled = true;
  bool Painting = false;
};
