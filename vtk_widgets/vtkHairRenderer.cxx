#include "vtkHairRenderer.h"

#include "vtkHairMeshConversion.h"
#include "vtkHairStrandSource.h"

#include "hair/AtomicFile.h"
#include "hair/Error.h"
#include "hair/Groom.h"
#include "hair/TriangleMesh.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace follicle
{
namespace
{
struct ViewDirection
{
  std::array<double, 3> towardsCamera; ///< from the focal point to the camera
  std::array<double, 3> up;
};

ViewDirection viewDirection(const std::string& view)
{
  if (view == "front")
  {
    return { { -1, 0, 0 }, { 0, 1, 0 } };
  }
  if (view == "back")
  {
    return { { 1, 0, 0 }, { 0, 1, 0 } };
  }
  if (view == "left")
  {
    return { { 0, 0, 1 }, { 0, 1, 0 } };
  }
  if (view == "right")
  {
    return { { 0, 0, -1 }, { 0, 1, 0 } };
  }
  if (view == "top")
  {
    return { { 0, 1, 0 }, { -1, 0, 0 } };
  }
  throw hair::Error("unknown view '" + view + "' (expected front, back, left, right or top)");
}

void checkOptions(const RenderOptions& options)
{
  if (options.width <= 0 || options.height <= 0)
  {
    throw hair::Error("render size must be positive, got " + std::to_string(options.width) + " × " +
      std::to_string(options.height));
  }
  if (!(options.zoom > 0.0))
  {
    throw hair::Error("zoom must be positive, got " + std::to_string(options.zoom));
  }
  if (!(options.lineWidth > 0.0))
  {
    throw hair::Error("line width must be positive, got " + std::to_string(options.lineWidth));
  }
  viewDirection(options.view);
  // VTK aborts the process when it cannot open a display; fail politely instead.
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    throw hair::Error("rendering needs an X display (VTK 9.1 on Debian has no EGL/OSMesa): "
                      "run under xvfb-run -a -s \"-screen 0 1280x1024x24\"");
  }
}

/// Grows @p bounds (xmin, xmax, ymin, ymax, zmin, zmax) to hold @p data's points.
void addBounds(vtkPolyData* data, double bounds[6], bool& any)
{
  if (!data || data->GetNumberOfPoints() == 0)
  {
    return;
  }
  double b[6];
  data->GetBounds(b);
  for (int axis = 0; axis < 3; ++axis)
  {
    bounds[2 * axis] = any ? std::min(bounds[2 * axis], b[2 * axis]) : b[2 * axis];
    bounds[2 * axis + 1] = any ? std::max(bounds[2 * axis + 1], b[2 * axis + 1]) : b[2 * axis + 1];
  }
  any = true;
}
} // namespace

vtkSmartPointer<vtkImageData> renderToImage(const hair::TriangleMesh& surface,
  const hair::Groom& groom,
  const RenderOptions& options)
{
  checkOptions(options);

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(options.background.data());
  double bounds[6] = { 0, 0, 0, 0, 0, 0 };
  bool anyBounds = false;

  if (options.showSurface && !surface.positions.empty() && !surface.faces.empty())
  {
    vtkSmartPointer<vtkPolyData> surfaceData = toPolyData(surface);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    if (surface.hasNormals())
    {
      mapper->SetInputData(surfaceData);
    }
    else
    {
      // Smooth shading needs point normals; keep the mesh's winding (TriangleMesh promises
      // outward faces) and do not split at creases, which would duplicate points.
      auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
      normals->SetInputData(surfaceData);
      normals->ComputePointNormalsOn();
      normals->ComputeCellNormalsOff();
      normals->SplittingOff();
      normals->ConsistencyOff();
      normals->AutoOrientNormalsOff();
      mapper->SetInputConnection(normals->GetOutputPort());
    }
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(
      options.skinColour[0], options.skinColour[1], options.skinColour[2]);
    actor->GetProperty()->SetInterpolationToGouraud();
    renderer->AddActor(actor);
    addBounds(surfaceData, bounds, anyBounds);
  }

  auto strands = vtkSmartPointer<vtkHairStrandSource>::New();
  strands->SetGroom(&groom);
  strands->Update();
  vtkPolyData* strandData = strands->GetOutput();
  if (strandData->GetNumberOfPoints() > 0)
  {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(strandData);
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("Colour");
    // The bytes are already display colours: no lookup table, no lighting.
    mapper->SetColorModeToDirectScalars();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    property->LightingOff();
    property->SetAmbient(1.0);
    property->SetDiffuse(0.0);
    property->SetSpecular(0.0);
    property->SetLineWidth(static_cast<float>(options.lineWidth));
    renderer->AddActor(actor);
    addBounds(strandData, bounds, anyBounds);
  }

  if (anyBounds)
  {
    const ViewDirection direction = viewDirection(options.view);
    const double centre[3] = {
      0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
    };
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] + direction.towardsCamera[0],
      centre[1] + direction.towardsCamera[1],
      centre[2] + direction.towardsCamera[2]);
    camera->SetViewUp(direction.up[0], direction.up[1], direction.up[2]);
    // ResetCamera keeps the view direction and moves back until the bounds fit.
    renderer->ResetCamera(bounds);
    camera->Zoom(options.zoom);
    renderer->ResetCameraClippingRange(bounds);
  }

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  // Multisampling makes edge pixels depend on the driver; image tests need them stable.
  window->SetMultiSamples(0);
  window->SetSize(options.width, options.height);
  window->AddRenderer(renderer);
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

void renderToPng(const hair::TriangleMesh& surface,
  const hair::Groom& groom,
  const RenderOptions& options,
  const std::string& pngPath)
{
  vtkSmartPointer<vtkImageData> image = renderToImage(surface, groom, options);

  // Same atomic-replace rule as libhair's writers: a unique sibling, then a rename.
  const std::filesystem::path temporary = hair::temporarySiblingPath(pngPath);
  bool failed = false;
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetClientData(&failed);
  callback->SetCallback([](vtkObject*, unsigned long, void* clientData, void*)
    { *static_cast<bool*>(clientData) = true; });
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->AddObserver(vtkCommand::ErrorEvent, callback);
  writer->SetInputData(image);
  writer->SetFileName(temporary.c_str());
  writer->Write();

  std::error_code ec;
  if (failed || writer->GetErrorCode() != 0 || !std::filesystem::exists(temporary, ec))
  {
    std::filesystem::remove(temporary, ec);
    throw hair::Error(pngPath + ": cannot write the PNG");
  }
  hair::replaceWithTemporary(temporary, pngPath);
}
} // namespace follicle
