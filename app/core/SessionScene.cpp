#include "SessionScene.h"

#include "HeatMap.h"
#include "MeshConversion.h"
#include "SurfaceTexture.h"
#include "VolumeWireframe.h"
#include "vtkHairBrushPicker.h"
#include "vtkHairSelfShadow.h"
#include "vtkHairStrandActor.h"
#include "vtkHairTiledStrands.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTexture.h>

#include "hair/growth/Groom.h"
#include "hair/mapping/Distortion.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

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
  , mirrorCircle_(vtkSmartPointer<vtkActor>::New())
  , mirrorSource_(vtkSmartPointer<vtkRegularPolygonSource>::New())
  , highlight_(vtkSmartPointer<vtkActor>::New())
  , highlightData_(vtkSmartPointer<vtkPolyData>::New())
  , picker_(vtkSmartPointer<vtkHairBrushPicker>::New())
{
  surface_->GetProperty()->SetColor(kSkin[0], kSkin[1], kSkin[2]);
  surface_->GetProperty()->SetSpecular(0.1);
  renderer_->AddActor(surface_);
  beforeRender_ = vtkSmartPointer<vtkCallbackCommand>::New();
  beforeRender_->SetClientData(this);
  beforeRender_->SetCallback([](vtkObject*, unsigned long, void* scene, void*)
    { static_cast<SessionScene*>(scene)->updateSkinShadow(); });
  renderer_->AddObserver(vtkCommand::StartEvent, beforeRender_);

  texture_->InterpolateOn();
  texture_->SetColorModeToDirectScalars();

  volume_->GetProperty()->SetRepresentationToWireframe();
  volume_->GetProperty()->SetColor(0.4, 0.7, 1.0);
  volume_->GetProperty()->SetOpacity(0.35);
  volume_->GetProperty()->LightingOff();
  volume_->PickableOff();
  volume_->VisibilityOff();
  renderer_->AddActor(volume_);

  for (auto [circle, source] : { std::pair{ brushCircle_.Get(), brushSource_.Get() },
         std::pair{ mirrorCircle_.Get(), mirrorSource_.Get() } })
  {
    source->GeneratePolygonOff();
    source->SetNumberOfSides(48);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(source->GetOutputPort());
    circle->SetMapper(mapper);
    circle->GetProperty()->SetColor(1.0, 0.85, 0.2);
    circle->GetProperty()->LightingOff();
    circle->GetProperty()->SetLineWidth(2.0f);
    circle->PickableOff();
    circle->VisibilityOff();
    renderer_->AddActor(circle);
  }
  // The mirror image is drawn thinner and paler: it follows, it does not lead.
  mirrorCircle_->GetProperty()->SetLineWidth(1.0f);
  mirrorCircle_->GetProperty()->SetOpacity(0.6);

  auto highlightMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  highlightMapper->SetInputData(highlightData_);
  highlightMapper->ScalarVisibilityOff();
  highlight_->SetMapper(highlightMapper);
  highlight_->GetProperty()->SetColor(0.3, 1.0, 1.0);
  highlight_->GetProperty()->LightingOff();
  highlight_->GetProperty()->SetLineWidth(4.0f);
  highlight_->GetProperty()->SetPointSize(9.0f);
  highlight_->GetProperty()->SetRenderPointsAsSpheres(true);
  highlight_->PickableOff();
  highlight_->VisibilityOff();
  renderer_->AddActor(highlight_);
}

SessionScene::~SessionScene()
{
  renderer_->RemoveObserver(beforeRender_);
  if (heatMap_)
  {
    renderer_->RemoveActor(heatMap_);
    renderer_->RemoveViewProp(legend_);
  }
  strands_->SetGroom(nullptr, renderer_);
  renderer_->RemoveActor(surface_);
  renderer_->RemoveActor(volume_);
  renderer_->RemoveActor(brushCircle_);
  renderer_->RemoveActor(mirrorCircle_);
  renderer_->RemoveActor(highlight_);
}

void SessionScene::rebuild(const StylingSession& session)
{
  rebuildSurface(session);
  // The preview (painting, camera drags, the wheel) draws about kPreviewStrands strands,
  // whatever the groom's size.
  const std::size_t count = session.groom().strandCount();
  strands_->SetPreviewStride(
    std::max(2, static_cast<int>((count + kPreviewStrands - 1) / kPreviewStrands)));
  strands_->SetGroom(&session.groom(), renderer_);
}

void SessionScene::poseChanged(const StylingSession& session)
{
  rebuildSurface(session);
  strands_->GroomChanged();
}

void SessionScene::rebuildSurface(const StylingSession& session)
{
  const hair::HairGrower& grower = session.grower();
  // The pose shown (an animation's frame, else the rest pose): what picking meets.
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
  updateTexture(session);
  updateHeatMap(session);
}

void SessionScene::updateSkinShadow()
{
  auto* mapper = vtkPolyDataMapper::SafeDownCast(surface_->GetMapper());
  if (!mapper || !surfaceData_)
  {
    return;
  }
  vtkHairStrandActor* look = strands_->GetAppearance();
  // The plain skin only: a painted map or a heat map shows its own colours.
  const bool shadowed = look->GetShadingMode() == vtkHairStrandActor::Marschner &&
    look->GetShadows() && strands_->GetVisibility() && surface_->GetVisibility() &&
    surface_->GetTexture() == nullptr;
  if (!shadowed)
  {
    mapper->ScalarVisibilityOff();
    skinShadowBuild_ = -1;
    return;
  }
  vtkHairSelfShadow* shadow = strands_->GetSelfShadow();
  double light[3];
  look->GetKeyLightDirection(renderer_, light);
  shadow->Update(light, look->GetShadowFibreWidth(renderer_, shadow));
  if (shadow->GetBuilds() == skinShadowBuild_ && surfaceData_.Get() == skinShadowData_ &&
    mapper->GetScalarVisibility())
  {
    return;
  }
  double colour[3];
  surface_->GetProperty()->GetColor(colour);
  shadow->ShadeSkin(surfaceData_, colour, vtkHairSelfShadow::SkinKeyShare);
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  skinShadowBuild_ = shadow->GetBuilds();
  skinShadowData_ = surfaceData_.Get();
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
  // The mapping's distortion is the rest pose's (the brush's mesh); it is shown on the pose.
  const hair::TriangleMesh& mesh = session.grower().displayMesh();
  const hair::DistortionReport report =
    hair::computeDistortion(session.brush().mesh(), session.grower().mapping());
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
  // Texture space is the rest pose's (the brush's mesh: the display mesh's vertices at rest).
  const std::vector<glm::vec2> uvs =
    surfaceTextureCoordinates(session.brush().mesh(), session.grower().mapping());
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

void SessionScene::showBrush(const SurfaceHit& hit,
  float radius,
  const std::optional<SurfaceHit>& mirrored)
{
  const auto place = [radius](vtkRegularPolygonSource* source, const SurfaceHit& at)
  {
    // Lifted off the surface a little so that the circle is not hidden by the skin.
    const glm::vec3 centre = at.position + at.normal * (0.02f * radius);
    source->SetCenter(centre.x, centre.y, centre.z);
    source->SetNormal(at.normal.x, at.normal.y, at.normal.z);
    source->SetRadius(radius);
  };
  place(brushSource_, hit);
  brushCircle_->VisibilityOn();
  if (mirrored)
  {
    place(mirrorSource_, *mirrored);
  }
  mirrorCircle_->SetVisibility(mirrored.has_value());
}

void SessionScene::hideBrush()
{
  brushCircle_->VisibilityOff();
  mirrorCircle_->VisibilityOff();
}

bool SessionScene::brushShown() const
{
  return brushCircle_->GetVisibility() != 0;
}

std::optional<glm::vec3> SessionScene::brushCentre() const
{
  if (brushCircle_->GetVisibility() == 0)
  {
    return std::nullopt;
  }
  const double* c = brushSource_->GetCenter();
  return glm::vec3(c[0], c[1], c[2]);
}

std::optional<glm::vec3> SessionScene::mirrorBrushCentre() const
{
  if (mirrorCircle_->GetVisibility() == 0)
  {
    return std::nullopt;
  }
  const double* c = mirrorSource_->GetCenter();
  return glm::vec3(c[0], c[1], c[2]);
}

void SessionScene::setBrushColour(const glm::vec3& colour)
{
  for (vtkActor* circle : { brushCircle_.Get(), mirrorCircle_.Get() })
  {
    circle->GetProperty()->SetColor(colour.x, colour.y, colour.z);
  }
}

double SessionScene::worldPerPixel(const glm::vec3& point) const
{
  vtkCamera* camera = renderer_->GetActiveCamera();
  const int* size = renderer_->GetSize();
  const double pixels = std::max(1, size[1]);
  if (camera->GetParallelProjection())
  {
    return 2.0 * camera->GetParallelScale() / pixels;
  }
  double position[3];
  double direction[3];
  camera->GetPosition(position);
  camera->GetDirectionOfProjection(direction);
  const double depth = (point.x - position[0]) * direction[0] +
    (point.y - position[1]) * direction[1] + (point.z - position[2]) * direction[2];
  const double halfAngle = 0.5 * camera->GetViewAngle() * vtkMath::Pi() / 180.0;
  return 2.0 * std::max(depth, 1e-9) * std::tan(halfAngle) / pixels;
}

void SessionScene::setHighlightedStrand(const StylingSession& session,
  std::optional<std::size_t> index)
{
  highlighted_.reset();
  highlight_->VisibilityOff();
  if (!index || !session.ready())
  {
    return;
  }
  const hair::Groom& groom = session.groom();
  const hair::StrandTile& tile = groom.tile(groom.singleStrandTileIndex());
  if (*index >= tile.strandCount())
  {
    return;
  }
  const int nodes = groom.nodesPerStrand();
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  lines->InsertNextCell(nodes);
  for (int k = 0; k < nodes; ++k)
  {
    const glm::vec3& p = tile.nodes[*index * static_cast<std::size_t>(nodes) + k];
    lines->InsertCellPoint(points->InsertNextPoint(p.x, p.y, p.z));
  }
  verts->InsertNextCell(1);
  verts->InsertCellPoint(0);
  highlightData_->SetPoints(points);
  highlightData_->SetLines(lines);
  highlightData_->SetVerts(verts);
  highlightData_->Modified();
  highlight_->VisibilityOn();
  highlighted_ = index;
}

void SessionScene::setShading(StrandShading shading, const hair::AppearanceParameters& appearance)
{
  vtkHairStrandActor* look = strands_->GetAppearance();
  applyShading(look, shading, appearance);
  look->SetRootToTip(appearance.rootToTip);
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
