#include "GroomRendering.h"

#include "CameraViews.h"
#include "MeshConversion.h"
#include "OffscreenRender.h"
#include "PngFile.h"
#include "SurfaceTexture.h"
#include "VolumeWireframe.h"
#include "vtkHairSelfShadow.h"
#include "vtkHairStrandActor.h"
#include "vtkHairStrandSource.h"

#include "hair/core/Error.h"
#include "hair/growth/Groom.h"
#include "hair/render/HairBsdf.h"
#include "hair/style/Image.h"
#include "hair/surface/TriangleMesh.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAlgorithm.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace follicle
{
namespace
{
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
  if (!(options.worldWidth >= 0.0) || !std::isfinite(options.worldWidth))
  {
    throw hair::Error(
      "world width must be 0 or positive, got " + std::to_string(options.worldWidth));
  }
  if (!(options.rootToTip >= 0.0 && options.rootToTip <= 1.0))
  {
    throw hair::Error("root-to-tip must be in [0, 1], got " + std::to_string(options.rootToTip));
  }
  if (!std::isfinite(options.lightAzimuth) || !(std::abs(options.lightElevation) <= 90.0))
  {
    throw hair::Error("light azimuth must be finite and elevation in [-90, 90] degrees");
  }
  viewDirection(options.view);
  requireDisplay("rendering");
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
  for (std::size_t axis = 0; axis < 3; ++axis)
  {
    bounds[2 * axis] = any ? std::min(bounds[2 * axis], b[2 * axis]) : b[2 * axis];
    bounds[2 * axis + 1] = any ? std::max(bounds[2 * axis + 1], b[2 * axis + 1]) : b[2 * axis + 1];
  }
  any = true;
}
} // namespace

std::optional<StrandShading> parseStrandShading(const std::string& name)
{
  if (name == "flat")
  {
    return StrandShading::Flat;
  }
  if (name == "kajiya-kay")
  {
    return StrandShading::KajiyaKay;
  }
  if (name == "marschner")
  {
    return StrandShading::Marschner;
  }
  return std::nullopt;
}

StrandShading shadingOf(const hair::AppearanceParameters& appearance)
{
  switch (appearance.shading)
  {
    case hair::ShadingModel::Marschner:
      return StrandShading::Marschner;
    case hair::ShadingModel::KajiyaKay:
      return StrandShading::KajiyaKay;
    case hair::ShadingModel::Flat:
      break;
  }
  return StrandShading::Flat;
}

void applyShading(vtkHairStrandActor* actor,
  StrandShading shading,
  const hair::AppearanceParameters& appearance)
{
  actor->SetShadingMode(shading == StrandShading::Marschner ? vtkHairStrandActor::Marschner
      : shading == StrandShading::KajiyaKay                 ? vtkHairStrandActor::KajiyaKay
                                                            : vtkHairStrandActor::Flat);
  actor->SetLongitudinalRoughness(appearance.longitudinalRoughness);
  actor->SetCuticleTilt(appearance.cuticleTilt);
  actor->SetRefractiveIndex(appearance.refractiveIndex);
  actor->SetShadows(appearance.shadows);
  const bool melanin = appearance.colourSource == hair::FibreColourSource::Melanin;
  actor->SetUseFibreColour(melanin);
  if (melanin)
  {
    const glm::vec3 colour = hair::colourFromAbsorption(
      hair::absorptionFromMelanin(appearance.eumelanin, appearance.pheomelanin),
      appearance.azimuthalRoughness);
    actor->SetFibreColour(colour.x, colour.y, colour.z);
  }
}

namespace
{
/**
 * The hair's shadow on the skin: the strands' self-shadow (shared with @p strands' actor, built
 * once for the frame) read at each skin vertex, and the skin's colour there darkened by the key
 * light's share it loses, as vertex colours.
 */
void shadeSkinUnderHair(vtkRenderer* renderer,
  vtkHairStrandActor* actor,
  vtkAlgorithm* strands,
  vtkPolyData* skin,
  vtkPolyDataMapper* skinMapper)
{
  auto shadow = vtkSmartPointer<vtkHairSelfShadow>::New();
  shadow->AddCaster(strands);
  actor->SetSelfShadow(shadow);
  double light[3];
  actor->GetKeyLightDirection(renderer, light);
  shadow->Update(light, actor->GetShadowFibreWidth(renderer, shadow));
  vtkActor* skinActor = nullptr;
  vtkCollectionSimpleIterator it;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal(it);
  while (vtkActor* a = actors->GetNextActor(it))
  {
    if (a->GetMapper() == skinMapper)
    {
      skinActor = a;
    }
  }
  if (!skinActor)
  {
    return;
  }
  double skinColour[3];
  skinActor->GetProperty()->GetColor(skinColour);
  shadow->ShadeSkin(skin, skinColour, vtkHairSelfShadow::SkinKeyShare);
  skinMapper->ScalarVisibilityOn();
  skinMapper->SetScalarModeToUsePointData();
  skinMapper->SetColorModeToDirectScalars();
}
} // namespace

vtkSmartPointer<vtkImageData> renderToImage(const hair::TriangleMesh& surface,
  const hair::Groom& groom,
  const RenderOptions& options,
  const RenderExtras& extras)
{
  checkOptions(options);
  const bool texture = options.textureSurface && extras.surfaceTexture &&
    !extras.surfaceTexture->empty() && extras.surfaceTexture->channels() > 0;
  if (texture && extras.surfaceUVs.size() != surface.positions.size())
  {
    throw hair::Error("surface texture needs one UV per vertex: got " +
      std::to_string(extras.surfaceUVs.size()) + " for " +
      std::to_string(surface.positions.size()) + " vertices");
  }

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(options.background.data());
  double bounds[6] = { 0, 0, 0, 0, 0, 0 };
  bool anyBounds = false;

  vtkSmartPointer<vtkPolyData> skinData;
  vtkSmartPointer<vtkPolyDataMapper> skinMapper;
  if (options.showSurface && !surface.positions.empty() && !surface.faces.empty())
  {
    vtkSmartPointer<vtkPolyData> surfaceData = toPolyData(surface);
    skinData = surfaceData;
    if (texture)
    {
      auto uvs = vtkSmartPointer<vtkFloatArray>::New();
      uvs->SetName("TextureUV");
      uvs->SetNumberOfComponents(2);
      uvs->SetNumberOfTuples(static_cast<vtkIdType>(extras.surfaceUVs.size()));
      for (std::size_t i = 0; i < extras.surfaceUVs.size(); ++i)
      {
        uvs->SetTypedTuple(static_cast<vtkIdType>(i), &extras.surfaceUVs[i].x);
      }
      surfaceData->GetPointData()->SetTCoords(uvs);
    }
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
    skinMapper = mapper;
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(
      options.skinColour[0], options.skinColour[1], options.skinColour[2]);
    if (texture)
    {
      // White, so that the lit texture shows the map as painted rather than tinted by skin.
      actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
      auto map = vtkSmartPointer<vtkTexture>::New();
      map->SetInputData(toVtkImage(*extras.surfaceTexture));
      map->InterpolateOn();
      map->RepeatOn(); // wrapping mappings give u slightly past 1 at the seam
      actor->SetTexture(map);
    }
    actor->GetProperty()->SetInterpolationToGouraud();
    renderer->AddActor(actor);
    addBounds(surfaceData, bounds, anyBounds);
  }

  if (options.showVolume && extras.volume)
  {
    vtkSmartPointer<vtkPolyData> volumeData = volumeWireframe(*extras.volume);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(volumeData);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    property->SetRepresentationToWireframe();
    property->LightingOff();
    property->SetColor(0.55, 0.8, 1.0);
    property->SetOpacity(0.35);
    renderer->AddActor(actor);
    addBounds(volumeData, bounds, anyBounds);
  }

  auto strands = vtkSmartPointer<vtkHairStrandSource>::New();
  strands->SetGroom(&groom);
  strands->Update();
  vtkPolyData* strandData = strands->GetOutput();
  vtkSmartPointer<vtkHairStrandActor> strandActor;
  if (strandData->GetNumberOfPoints() > 0)
  {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(strandData);
    // The actor sets up the mapper: colours as direct scalars, shading attributes if needed.
    auto actor = vtkSmartPointer<vtkHairStrandActor>::New();
    strandActor = actor;
    actor->SetMapper(mapper);
    applyShading(actor, options.shading, options.fibre);
    actor->SetRootToTip(options.rootToTip);
    actor->SetTipAlpha(options.tipAlpha);
    if (options.tipAlpha < 1.0)
    {
      // Order-independent transparency for the fading tips (VTK 9.1's dual depth peeling).
      renderer->SetUseDepthPeeling(1);
      renderer->SetMaximumNumberOfPeels(8);
      renderer->SetOcclusionRatio(0.0);
    }
    actor->SetLineWidth(options.lineWidth);
    actor->SetWorldWidth(options.worldWidth);
    actor->SetKeyLightAzimuth(options.lightAzimuth);
    actor->SetKeyLightElevation(options.lightElevation);
    renderer->AddActor(actor);
    addBounds(strandData, bounds, anyBounds);
  }

  if (anyBounds)
  {
    frameBounds(renderer, bounds, viewDirection(options.view), options.zoom);
  }
  if (strandActor && skinData && options.shading == StrandShading::Marschner &&
    options.fibre.shadows)
  {
    shadeSkinUnderHair(renderer, strandActor, strands, skinData, skinMapper);
  }

  vtkSmartPointer<vtkRenderWindow> window = makeOffscreenWindow(options.width, options.height);
  window->AddRenderer(renderer);
  return captureImage(window);
}

void renderToPng(const hair::TriangleMesh& surface,
  const hair::Groom& groom,
  const RenderOptions& options,
  const std::string& pngPath,
  const RenderExtras& extras)
{
  writePngAtomically(renderToImage(surface, groom, options, extras), pngPath);
}
} // namespace follicle
