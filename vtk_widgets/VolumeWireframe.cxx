#include "VolumeWireframe.h"

#include "hair/surface/BoundingVolume.h"

#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

namespace follicle
{
vtkSmartPointer<vtkPolyData> volumeWireframe(const hair::BoundingVolume& volume)
{
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(16);
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      // glm is column-major: axes[column] is the unit axis that radii[column] scales.
      matrix->SetElement(row, column, volume.axes[column][row] * volume.radii[column]);
    }
    matrix->SetElement(row, 3, volume.centre[row]);
  }
  auto transform = vtkSmartPointer<vtkTransform>::New();
  transform->SetMatrix(matrix);
  auto filter = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->SetTransform(transform);
  filter->Update();
  vtkSmartPointer<vtkPolyData> output = filter->GetOutput();
  return output;
}
} // namespace follicle
