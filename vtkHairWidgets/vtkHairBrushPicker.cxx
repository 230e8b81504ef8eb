#include "vtkHairBrushPicker.h"

#include <vtkActor.h>
#include <vtkCellPicker.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkObjectFactory.h>
#include <vtkRenderer.h>
#include <vtkStaticCellLocator.h>

#include <cmath>

vtkStandardNewMacro(vtkHairBrushPicker);

vtkHairBrushPicker::vtkHairBrushPicker()
  : Picker(vtkSmartPointer<vtkCellPicker>::New())
  , Locator(vtkSmartPointer<vtkStaticCellLocator>::New())
{
  this->Picker->PickFromListOn();
  this->Picker->SetTolerance(0.0);
}

vtkHairBrushPicker::~vtkHairBrushPicker() = default;

void vtkHairBrushPicker::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FaceId: " << this->FaceId << "\n";
  os << indent << "Position: " << this->Position[0] << " " << this->Position[1] << " "
     << this->Position[2] << "\n";
}

void vtkHairBrushPicker::SetSurface(vtkActor* surface)
{
  this->Picker->InitializePickList();
  this->Picker->RemoveAllLocators();
  this->Surface = surface;
  if (!surface || !surface->GetMapper())
  {
    return;
  }
  this->Picker->AddPickList(surface);
  surface->GetMapper()->Update();
  if (vtkDataSet* data = surface->GetMapper()->GetInput())
  {
    this->Locator->SetDataSet(data);
    this->Locator->BuildLocator();
    this->Picker->AddLocator(this->Locator);
  }
  this->Modified();
}

bool vtkHairBrushPicker::Pick(double x, double y, vtkRenderer* renderer)
{
  if (!this->Surface || !renderer)
  {
    return false;
  }
  if (this->Picker->Pick(x, y, 0.0, renderer) == 0 || this->Picker->GetCellId() < 0)
  {
    return false;
  }
  this->FaceId = this->Picker->GetCellId();
  const double* r = this->Picker->GetPCoords();
  // A triangle's parametric coordinates (r, s) weigh its points 1 - r - s, r, s.
  this->Barycentric[0] = 1.0 - r[0] - r[1];
  this->Barycentric[1] = r[0];
  this->Barycentric[2] = r[1];
  this->Picker->GetMapperPosition(this->Position);
  this->Picker->GetMapperNormal(this->Normal);
  const double length = std::sqrt(this->Normal[0] * this->Normal[0] +
    this->Normal[1] * this->Normal[1] + this->Normal[2] * this->Normal[2]);
  if (length > 0.0)
  {
    for (double& c : this->Normal)
    {
      c /= length;
    }
  }
  return true;
}
