#include "vtkHairBrushInteractorStyle.h"

#include <vtkCallbackCommand.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

vtkStandardNewMacro(vtkHairBrushInteractorStyle);

void vtkHairBrushInteractorStyle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PaintingEnabled: " << this->PaintingEnabled << "\n";
  os << indent << "Painting: " << this->Painting << "\n";
}

void vtkHairBrushInteractorStyle::Emit(unsigned long event)
{
  int position[2] = { 0, 0 };
  if (this->Interactor)
  {
    this->Interactor->GetEventPosition(position);
  }
  this->InvokeEvent(event, position);
}

void vtkHairBrushInteractorStyle::OnLeftButtonDown()
{
  if (this->PaintingEnabled && this->Interactor && !this->Interactor->GetAltKey())
  {
    this->FindPokedRenderer(
      this->Interactor->GetEventPosition()[0], this->Interactor->GetEventPosition()[1]);
    this->Painting = true;
    this->Emit(StrokeStartEvent);
    return;
  }
  this->Superclass::OnLeftButtonDown();
}

void vtkHairBrushInteractorStyle::OnLeftButtonUp()
{
  if (this->Painting)
  {
    this->Painting = false;
    this->Emit(StrokeEndEvent);
    return;
  }
  this->Superclass::OnLeftButtonUp();
}

void vtkHairBrushInteractorStyle::OnRightButtonDown()
{
  if (!this->Interactor)
  {
    return;
  }
  this->FindPokedRenderer(
    this->Interactor->GetEventPosition()[0], this->Interactor->GetEventPosition()[1]);
  if (!this->CurrentRenderer)
  {
    return;
  }
  this->GrabFocus(this->EventCallbackCommand);
  if (this->Interactor->GetShiftKey())
  {
    this->StartPan();
  }
  else
  {
    this->StartRotate();
  }
}

void vtkHairBrushInteractorStyle::OnRightButtonUp()
{
  if (this->State == VTKIS_PAN)
  {
    this->EndPan();
  }
  else if (this->State == VTKIS_ROTATE)
  {
    this->EndRotate();
  }
  if (this->Interactor)
  {
    this->ReleaseFocus();
  }
}

void vtkHairBrushInteractorStyle::OnMouseMove()
{
  if (this->Painting)
  {
    this->Emit(StrokeMoveEvent);
    return;
  }
  if (this->State == VTKIS_NONE)
  {
    this->Emit(HoverEvent);
  }
  this->Superclass::OnMouseMove();
}
