#include "SessionScene.h"

#include "HeatMap.h"
#include "MeshConversion.h"
#include "SurfaceTexture.h"
#include "VolumeWireframe.h"
#include "vtkHairBrushPicker.h"
#include "vtkHairStrandActor.h"
#include "vtkHairTiledStrands.h"

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTexture.h>

#include "hair/mapping/Distortion.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace follicle
{
namespace
{
constexpr double kSkin[3] = { 0.87, 0.72, 0.63 };
}

hair::Image displayImage(const hair::Style& style, SurfaceLayer layer)
{
  switch (layer)
  {
    case SurfaceLayer::Placement:
      return style.placement.image;
    case SurfaceLayer::Colour:
      return style.colour.image;
    case SurfaceLayer::Comb:
    {
      hair::Image image = style.comb.image;
      for (float& v : image.pixels())
      {
        v = 0.5f + 0.5f * v;
      }
      return image;
    }
    default:
      break;
  }
  return {};
}

namespace
{
bool isHeatMap(SurfaceLayer layer)
{
  return layer == SurfaceLayer::AreaDistortion || layer == SurfaceLayer::StretchDistortion ||
    layer == SurfaceLayer::AngleDistortion;
}
} // namespace

SessionScene::SessionScene(vtkRenderer* renderer)
  : renderer_(renderer)
  , strands_(vtkSmartPointer<vtkHairTiledStrands>::New())
  , surface_(vtkSmartPointer<vtkActor>::New())
  , texture_(vtkSmartPointer<vtkTexture>::New())
  , volume_(vtkSmartPointer<vtkActor>::New())
  , brushCircle_(vtkSmartPointer<vtkActor>::New())
  , brushSource_(vtkSmartPointer<vtkRegularPolygonSource>::New())
  , picker_(vtkSmartPointer<vtkHairBrushPicker>::New())
{
  surface_->GetProperty()->SetColor(kSkin[0], kSkin[1], kSkin[2]);
  surface_->GetProperty()->SetSpecular(0.1);
  renderer_->AddActor(surface_);

  texture_->InterpolateOn();
  texture_->SetColorModeToDirectScalars();

  volume_->GetProperty()->SetRepresentationToWireframe();
  volume_->GetProperty()->SetColor(0.4, 0.7, 1.0);
  volume_->GetProperty()->SetOpacity(0.35);
  volume_->GetProperty()->LightingOff();
  volume_->PickableOff();
  volume_->VisibilityOff();
  renderer_->AddActor(volume_);

  brushSource_->GeneratePolygonOff();
  brushSource_->SetNumberOfSides(48);
  auto brushMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  brushMapper->SetInputConnection(brushSource_->GetOutputPort());
  brushCircle_->SetMapper(brushMapper);
  brushCircle_->GetProperty()->SetColor(1.0, 0.85, 0.2);
  brushCircle_->GetProperty()->LightingOff();
  brushCircle_->GetProperty()->SetLineWidth(2.0f);
  brushCircle_->PickableOff();
  brushCircle_->VisibilityOff();
  renderer_->AddActor(brushCircle_);
}

SessionScene::~SessionScene()
{
  if (heatMap_)
  {
    renderer_->RemoveActor(heatMap_);
    renderer_->RemoveViewProp(legend_);
  }
  strands_->SetGroom(nullptr, renderer_);
  renderer_->RemoveActor(surface_);
  renderer_->RemoveActor(volume_);
  renderer_->RemoveActor(brushCircle_);
}

void SessionScene::rebuild(const StylingSession& session)
{
  const hair::HairGrower& grower = session.grower();
  surfaceData_ = toPolyData(grower.displayMesh());
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(surfaceData_);
  mapper->ScalarVisibilityOff();
  surface_->SetMapper(mapper);
  picker_->SetSurface(surface_);

  hasVolume_ = grower.volume().has_value();
  if (hasVolume_)
  {
    auto volumeMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    volumeMapper->SetInputData(volumeWireframe(*grower.volume()));
    volume_->SetMapper(volumeMapper);
  }
  volume_->SetVisibility(hasVolume_ && showVolume_);

  // The painting preview draws about 25,000 strands, whatever the groom's size.
  const std::size_t count = session.groom().strandCount();
  strands_->SetPreviewStride(std::max(2, static_cast<int>((count + 24999) / 25000)));
  strands_->SetGroom(&session.groom(), renderer_);
  updateTexture(session);
  updateHeatMap(session);
}

void SessionScene::groomChanged()
{
  strands_->GroomChanged();
}

void SessionScene::tilesChanged(const std::vector<std::size_t>& tiles)
{
  strands_->TilesChanged(tiles);
}

void SessionScene::mapsChanged(const StylingSession& session)
{
  if (layer_ != SurfaceLayer::Skin && layer_ != SurfaceLayer::Hidden)
  {
    updateTexture(session);
  }
}

void SessionScene::updateHeatMap(const StylingSession& session)
{
  if (heatMap_)
  {
    renderer_->RemoveActor(heatMap_);
    renderer_->RemoveViewProp(legend_);
    heatMap_ = nullptr;
    legend_ = nullptr;
    picker_->SetSurface(surface_);
  }
  if (!isHeatMap(layer_) || !session.ready())
  {
    return;
  }
  const hair::TriangleMesh& mesh = session.grower().displayMesh();
  const hair::DistortionReport report = hair::computeDistortion(mesh, session.grower().mapping());
  const HeatMapMetric metric = layer_ == SurfaceLayer::AreaDistortion
    ? HeatMapMetric::AreaLog2
    : (layer_ == SurfaceLayer::StretchDistortion ? HeatMapMetric::StretchL2 : HeatMapMetric::Angle);
  HeatMapScene scene =
    makeHeatMapScene(mesh, heatMapValues(report, metric), heatMapScale(report, metric));
  heatMap_ = scene.surface;
  legend_ = scene.legend;
  renderer_->AddActor(heatMap_);
  renderer_->AddViewProp(legend_);
  // The same faces in the same order: brushes keep working on the heat map.
  picker_->SetSurface(heatMap_);
}

void SessionScene::updateTexture(const StylingSession& session)
{
  if (!surfaceData_)
  {
    return;
  }
  // A heat map shows its own copy of the surface; the skin stays for picking, unseen.
  surface_->SetVisibility(layer_ != SurfaceLayer::Hidden && !isHeatMap(layer_));
  const hair::Image image = displayImage(session.style(), layer_);
  if (image.empty())
  {
    surface_->SetTexture(nullptr);
    surface_->GetProperty()->SetColor(kSkin[0], kSkin[1], kSkin[2]);
    return;
  }
  const std::vector<glm::vec2> uvs =
    surfaceTextureCoordinates(session.grower().displayMesh(), session.grower().mapping());
  if (uvs.size() != static_cast<std::size_t>(surfaceData_->GetNumberOfPoints()))
  {
    surface_->SetTexture(nullptr);
    return;
  }
  auto tcoords = vtkSmartPointer<vtkFloatArray>::New();
  tcoords->SetName("MapUV");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(static_cast<vtkIdType>(uvs.size()));
  for (std::size_t i = 0; i < uvs.size(); ++i)
  {
    tcoords->SetTypedTuple(static_cast<vtkIdType>(i), &uvs[i].x);
  }
  surfaceData_->GetPointData()->SetTCoords(tcoords);
  texture_->SetInputData(toVtkImage(image));
  surface_->SetTexture(texture_);
  surface_->GetProperty()->SetColor(1.0, 1.0, 1.0);
}

std::optional<SurfaceHit> SessionScene::pick(double x, double y) const
{
  if (!surfaceData_ || !picker_->Pick(x, y, renderer_))
  {
    return std::nullopt;
  }
  SurfaceHit hit;
  hit.face = static_cast<std::size_t>(picker_->GetFaceId());
  const double* p = picker_->GetPosition();
  const double* n = picker_->GetNormal();
  hit.position =
    glm::vec3(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  hit.normal =
    glm::vec3(static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2]));
  return hit;
}

void SessionScene::showBrush(const SurfaceHit& hit, float radius)
{
  // Lifted off the surface a little so that the circle is not hidden by the skin.
  const glm::vec3 centre = hit.position + hit.normal * (0.02f * radius);
  brushSource_->SetCenter(centre.x, centre.y, centre.z);
  brushSource_->SetNormal(hit.normal.x, hit.normal.y, hit.normal.z);
  brushSource_->SetRadius(radius);
  brushCircle_->VisibilityOn();
}

void SessionScene::hideBrush()
{
  brushCircle_->VisibilityOff();
}

void SessionScene::setShading(StrandShading shading, double rootToTip)
{
  vtkHairStrandActor* look = strands_->GetAppearance();
  look->SetShadingMode(
    shading == StrandShading::KajiyaKay ? vtkHairStrandActor::KajiyaKay : vtkHairStrandActor::Flat);
  look->SetRootToTip(rootToTip);
  strands_->AppearanceChanged();
}

void SessionScene::setSurfaceLayer(SurfaceLayer layer, const StylingSession& session)
{
  layer_ = layer;
  updateTexture(session);
  updateHeatMap(session);
}

void SessionScene::setShowVolume(bool show)
{
  showVolume_ = show;
  volume_->SetVisibility(hasVolume_ && showVolume_);
}

void SessionScene::setShowStrands(bool show)
{
  strands_->SetVisibility(show);
}

void SessionScene::setPreview(bool preview)
{
  strands_->SetPreview(preview);
}

vtkHairTiledStrands* SessionScene::strands() const
{
  return strands_;
}

vtkActor* SessionScene::surfaceActor() const
{
  return surface_;
}

void SessionScene::resetCamera()
{
  renderer_->ResetCamera();
}
} // namespace follicle
