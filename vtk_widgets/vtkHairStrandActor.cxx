#include "vtkHairStrandActor.h"
#include "vtkHairSelfShadow.h"
#include "vtkHairStrandSource.h" // for the array names

#include "FollicleShaders.h" // generated from shaders/*.glsl

#include <vtkAlgorithm.h>
#include <vtkCamera.h>
#include <vtkDataObject.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkUniforms.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

vtkStandardNewMacro(vtkHairStrandActor);

namespace
{
/// The point array the actor gives its input in Marschner mode: the key light's transmittance.
constexpr const char* kShadowArray = "ShadowTransmittance";
} // namespace

vtkHairStrandActor::vtkHairStrandActor()
{
  // Strand colours are display colours: VTK's own lighting must never touch them. The shaders
  // replace the lighting block, and in plain flat mode this is VTK's unlit path.
  vtkProperty* property = this->GetProperty();
  property->LightingOff();
  property->SetAmbient(1.0);
  property->SetDiffuse(0.0);
  property->SetSpecular(0.0);
}

vtkHairStrandActor::~vtkHairStrandActor() = default;

void vtkHairStrandActor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* modes[] = { "Flat", "KajiyaKay", "Marschner" };
  os << indent << "ShadingMode: " << modes[this->ShadingMode] << "\n";
  os << indent << "RootToTip: " << this->RootToTip << "\n";
  os << indent << "Ambient: " << this->Ambient << "\n";
  os << indent << "Diffuse: " << this->Diffuse << "\n";
  os << indent << "Specular: " << this->Specular << "\n";
  os << indent << "Shininess: " << this->Shininess << "\n";
  os << indent << "HeadlightIntensity: " << this->HeadlightIntensity << "\n";
  os << indent << "KeyLightIntensity: " << this->KeyLightIntensity << "\n";
  os << indent << "KeyLightAzimuth: " << this->KeyLightAzimuth << "\n";
  os << indent << "KeyLightElevation: " << this->KeyLightElevation << "\n";
  os << indent << "LineWidth: " << this->LineWidth << "\n";
  os << indent << "WorldWidth: " << this->WorldWidth << "\n";
  os << indent << "MinimumLineWidth: " << this->MinimumLineWidth << "\n";
  os << indent << "RenderedLineWidth: " << this->RenderedLineWidth << "\n";
  os << indent << "NodeWidths: " << (this->NodeWidths ? "on" : "off") << "\n";
  os << indent << "LongitudinalRoughness: " << this->LongitudinalRoughness << "\n";
  os << indent << "CuticleTilt: " << this->CuticleTilt << "\n";
  os << indent << "RefractiveIndex: " << this->RefractiveIndex << "\n";
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "FibreColour: " << this->FibreColour[0] << " " << this->FibreColour[1] << " "
     << this->FibreColour[2] << (this->UseFibreColour ? " (used)" : " (unused)") << "\n";
  os << indent << "Shadows: " << (this->Shadows ? "on" : "off") << "\n";
  os << indent << "ShadowWidth: " << this->ShadowWidth << "\n";
  os << indent << "TipAlpha: " << this->TipAlpha << "\n";
  os << indent << "SelfShadow: " << this->SelfShadow.Get() << "\n";
  os << indent << "ShadowUpdates: " << this->ShadowUpdates << "\n";
}

void vtkHairStrandActor::SetFibreColour(double r, double g, double b)
{
  const double colour[3] = {
    std::clamp(r, 1e-4, 1.0), std::clamp(g, 1e-4, 1.0), std::clamp(b, 1e-4, 1.0)
  };
  if (!std::equal(colour, colour + 3, this->FibreColour))
  {
    std::copy(colour, colour + 3, this->FibreColour);
    this->Modified();
  }
}

void vtkHairStrandActor::SetSelfShadow(vtkHairSelfShadow* shadow)
{
  if (this->SelfShadow != shadow)
  {
    this->SelfShadow = shadow;
    this->Modified();
  }
}

void vtkHairStrandActor::CopyAppearance(vtkHairStrandActor* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->SetShadingMode(other->ShadingMode);
  this->SetRootToTip(other->RootToTip);
  this->SetAmbient(other->Ambient);
  this->SetDiffuse(other->Diffuse);
  this->SetSpecular(other->Specular);
  this->SetShininess(other->Shininess);
  this->SetHeadlightIntensity(other->HeadlightIntensity);
  this->SetKeyLightIntensity(other->KeyLightIntensity);
  this->SetKeyLightAzimuth(other->KeyLightAzimuth);
  this->SetKeyLightElevation(other->KeyLightElevation);
  this->SetLineWidth(other->LineWidth);
  this->SetWorldWidth(other->WorldWidth);
  this->SetMinimumLineWidth(other->MinimumLineWidth);
  this->SetNodeWidths(other->NodeWidths);
  this->SetLongitudinalRoughness(other->LongitudinalRoughness);
  this->SetCuticleTilt(other->CuticleTilt);
  this->SetRefractiveIndex(other->RefractiveIndex);
  this->SetExposure(other->Exposure);
  this->SetFibreColour(other->FibreColour[0], other->FibreColour[1], other->FibreColour[2]);
  this->SetUseFibreColour(other->UseFibreColour);
  this->SetShadows(other->Shadows);
  this->SetShadowWidth(other->ShadowWidth);
  this->SetTipAlpha(other->TipAlpha);
}

vtkTypeBool vtkHairStrandActor::HasTranslucentPolygonalGeometry()
{
  return this->TipAlpha < 1.0 || this->Superclass::HasTranslucentPolygonalGeometry();
}

vtkTypeBool vtkHairStrandActor::HasOpaqueGeometry()
{
  return this->TipAlpha >= 1.0 && this->Superclass::HasOpaqueGeometry();
}

double vtkHairStrandActor::PixelsPerWorldUnit(vtkRenderer* renderer, double depth)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const int* size = renderer->GetSize();
  const double height = std::max(1, size[1]);
  if (camera->GetParallelProjection())
  {
    return height / (2.0 * std::max(camera->GetParallelScale(), 1e-30));
  }
  const double halfAngle = vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle());
  return height / (2.0 * std::max(depth, 1e-30) * std::tan(halfAngle));
}

double vtkHairStrandActor::CentreDepth(vtkRenderer* renderer)
{
  double bounds[6];
  this->GetBounds(bounds);
  return DepthOf(renderer, bounds);
}

double vtkHairStrandActor::DepthOf(vtkRenderer* renderer, const double bounds[6])
{
  // The view-space depth of the centre of @p bounds: what perspective divides by.
  vtkCamera* camera = renderer->GetActiveCamera();
  double position[3];
  double direction[3];
  camera->GetPosition(position);
  camera->GetDirectionOfProjection(direction);
  const double centre[3] = {
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
  };
  const double toCentre[3] = {
    centre[0] - position[0], centre[1] - position[1], centre[2] - position[2]
  };
  double depth = vtkMath::Dot(toCentre, direction);
  if (!(depth > 0.0) || !vtkMath::AreBoundsInitialized(bounds))
  {
    depth = camera->GetDistance();
  }
  return depth;
}

void vtkHairStrandActor::UpdateLineWidth(vtkRenderer* renderer)
{
  double width = this->LineWidth;
  if (this->WorldWidth > 0.0)
  {
    const double depth = this->CentreDepth(renderer);
    width = this->WorldWidth * PixelsPerWorldUnit(renderer, depth);
    width = std::max(width, this->MinimumLineWidth);
  }
  // Eighths of a pixel: a property change rebuilds the shader, so do not change it needlessly.
  width = std::max(0.125, std::round(width * 8.0) / 8.0);
  this->RenderedLineWidth = width;
  if (this->AppliedState == ShaderState::Widths)
  {
    // Per-node widths: wider than the driver draws, so that VTK 9.1 expands every segment into
    // a quad in its geometry shader, which our shaders then scale node by node. Constant, so
    // that it never rebuilds the shader; the widths themselves are uniforms and attributes.
    auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
    const double hardware = window ? window->GetMaximumHardwareLineWidth() : 1.0;
    this->ForcedLineWidth = std::floor(std::max(hardware, 1.0)) + 1.0;
    this->GetProperty()->SetLineWidth(static_cast<float>(this->ForcedLineWidth));
    return;
  }
  this->GetProperty()->SetLineWidth(static_cast<float>(width));
}

bool vtkHairStrandActor::InputHasNodeWidths(vtkPolyDataMapper* mapper) const
{
  if (!this->NodeWidths || mapper->GetNumberOfInputConnections(0) == 0)
  {
    return false;
  }
  // The mapper has not updated its input yet at this point of the first render.
  mapper->Update();
  vtkPolyData* input = mapper->GetInput();
  return input && input->GetPointData()->GetArray(follicle::strand_arrays::kWidth) != nullptr;
}

void vtkHairStrandActor::UpdateShaders(vtkPolyDataMapper* mapper)
{
  // The colours are the strands' own; setters that change nothing do not modify the mapper.
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(follicle::strand_arrays::kColour);
  mapper->SetColorModeToDirectScalars();

  ShaderState wanted = this->ShadingMode == Flat && this->RootToTip <= 0.0 && this->TipAlpha >= 1.0
    ? ShaderState::Plain
    : ShaderState::Custom;
  if (this->InputHasNodeWidths(mapper))
  {
    wanted = ShaderState::Widths;
  }
  const bool marschner = wanted != ShaderState::Plain && this->ShadingMode == Marschner;
  if (wanted == this->AppliedState && marschner == this->AppliedMarschner &&
    mapper == this->AppliedMapper)
  {
    return;
  }
  vtkShaderProperty* shaders = this->GetShaderProperty();
  shaders->ClearAllShaderReplacements();
  mapper->RemoveAllVertexAttributeMappings();
  if (wanted != ShaderState::Plain)
  {
    mapper->MapDataArrayToVertexAttribute("hairTangentMC",
      follicle::strand_arrays::kTangent,
      vtkDataObject::FIELD_ASSOCIATION_POINTS,
      -1);
    mapper->MapDataArrayToVertexAttribute("hairParameterMC",
      follicle::strand_arrays::kStrandParameter,
      vtkDataObject::FIELD_ASSOCIATION_POINTS,
      -1);
    // replaceFirst: ours go in before VTK's own; each keeps the tag it replaces (except the
    // lighting block, which is ours alone) so that VTK still fills it in.
    namespace glsl = follicle::shaders;
    std::string vsDec = glsl::HairStrandVSDec;
    std::string vsImpl = glsl::HairStrandVSImpl;
    std::string gsDec = glsl::HairStrandGSDec;
    std::string gsImpl = glsl::HairStrandGSImpl;
    if (marschner)
    {
      mapper->MapDataArrayToVertexAttribute(
        "hairShadowMC", kShadowArray, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
      vsDec = glsl::HairStrandMarschnerVSDec + vsDec;
    }
    if (wanted == ShaderState::Widths)
    {
      mapper->MapDataArrayToVertexAttribute("hairWidthMC",
        follicle::strand_arrays::kWidth,
        vtkDataObject::FIELD_ASSOCIATION_POINTS,
        -1);
      vsDec += glsl::HairStrandWidthVSDec;
      vsImpl += glsl::HairStrandWidthVSImpl;
      gsDec += glsl::HairStrandWidthGSDec;
      gsImpl += glsl::HairStrandWidthGSImpl;
    }
    shaders->AddVertexShaderReplacement("//VTK::PositionVC::Dec", true, vsDec, false);
    shaders->AddVertexShaderReplacement("//VTK::PositionVC::Impl", true, vsImpl, false);
    shaders->AddGeometryShaderReplacement("//VTK::Output::Dec", true, gsDec, false);
    shaders->AddGeometryShaderReplacement("//VTK::Picking::Impl", true, gsImpl, false);
    shaders->AddFragmentShaderReplacement("//VTK::Light::Dec", true, glsl::HairStrandFSDec, false);
    shaders->AddFragmentShaderReplacement(
      "//VTK::Light::Impl", true, glsl::HairStrandFSLight, false);
  }
  this->AppliedState = wanted;
  this->AppliedMarschner = marschner;
  this->AppliedMapper = mapper;
  this->UniformsSet = false;
}

void vtkHairStrandActor::UpdateUniforms(vtkRenderer* renderer)
{
  if (this->AppliedState == ShaderState::Plain || this->AppliedState == ShaderState::Unset)
  {
    return;
  }
  // View coordinates: x right, y up, z towards the viewer; (0, 0, 1) is the headlight.
  double key[3];
  this->KeyLightInView(key);
  const double parallel = renderer->GetActiveCamera()->GetParallelProjection() ? 1.0 : 0.0;
  const bool widths = this->AppliedState == ShaderState::Widths;
  // Pixels per world unit at unit clip w (the vertex shader divides by each node's w).
  const double pixelsPerUnit = widths ? PixelsPerWorldUnit(renderer, 1.0) : 0.0;
  const double betaM = this->LongitudinalRoughness;
  // Chiang et al. 2016's longitudinal width for βm (the standard deviation of the R lobe).
  const double lobeWidth = 0.726 * betaM + 0.812 * betaM * betaM + 3.7 * std::pow(betaM, 20.0);
  const bool shadowed = this->ShadingMode == Marschner && this->Shadows;
  const double values[26] = { static_cast<double>(this->ShadingMode),
    this->RootToTip,
    this->Ambient,
    this->Diffuse,
    this->Specular,
    this->Shininess,
    this->HeadlightIntensity,
    this->KeyLightIntensity,
    key[0],
    key[1],
    key[2],
    parallel,
    pixelsPerUnit,
    widths ? this->RenderedLineWidth : 0.0,
    widths ? this->MinimumLineWidth : 0.0,
    widths ? this->ForcedLineWidth : 0.0,
    lobeWidth,
    vtkMath::RadiansFromDegrees(this->CuticleTilt),
    this->RefractiveIndex,
    this->Exposure,
    this->UseFibreColour ? 1.0 : 0.0,
    this->FibreColour[0],
    this->FibreColour[1],
    this->FibreColour[2],
    shadowed ? 1.0 : 0.0,
    this->TipAlpha };
  if (this->UniformsSet && std::equal(std::begin(values), std::end(values), this->AppliedUniforms))
  {
    return;
  }
  vtkUniforms* uniforms = this->GetShaderProperty()->GetVertexCustomUniforms();
  uniforms->SetUniformi("hairMode", this->ShadingMode);
  uniforms->SetUniformf("hairRootToTip", static_cast<float>(this->RootToTip));
  uniforms->SetUniformf("hairAmbient", static_cast<float>(this->Ambient));
  uniforms->SetUniformf("hairDiffuse", static_cast<float>(this->Diffuse));
  uniforms->SetUniformf("hairSpecular", static_cast<float>(this->Specular));
  uniforms->SetUniformf("hairShininess", static_cast<float>(this->Shininess));
  uniforms->SetUniformf("hairHeadlight", static_cast<float>(this->HeadlightIntensity));
  uniforms->SetUniformf("hairKeyIntensity", static_cast<float>(this->KeyLightIntensity));
  uniforms->SetUniform3f("hairKeyLight", key);
  uniforms->SetUniformi("hairParallel", static_cast<int>(parallel));
  uniforms->SetUniformf("hairLobeWidth", static_cast<float>(lobeWidth));
  uniforms->SetUniformf("hairTilt", static_cast<float>(values[16]));
  uniforms->SetUniformf("hairEta", static_cast<float>(this->RefractiveIndex));
  uniforms->SetUniformf("hairExposure", static_cast<float>(this->Exposure));
  uniforms->SetUniformi("hairUseFibreColour", this->UseFibreColour ? 1 : 0);
  uniforms->SetUniform3f("hairFibreColour", this->FibreColour);
  uniforms->SetUniformf("hairShadowStrength", shadowed ? 1.0f : 0.0f);
  uniforms->SetUniformf("hairTipAlpha", static_cast<float>(this->TipAlpha));
  if (widths)
  {
    uniforms->SetUniformf("hairPixelsPerUnit", static_cast<float>(pixelsPerUnit));
    uniforms->SetUniformf("hairFallbackWidth", static_cast<float>(this->RenderedLineWidth));
    uniforms->SetUniformf("hairMinimumWidth", static_cast<float>(this->MinimumLineWidth));
    uniforms->SetUniformf("hairForcedWidth", static_cast<float>(this->ForcedLineWidth));
  }
  std::copy(std::begin(values), std::end(values), this->AppliedUniforms);
  this->UniformsSet = true;
}

void vtkHairStrandActor::Render(vtkRenderer* renderer, vtkMapper* mapper)
{
  if (auto* polyDataMapper = vtkPolyDataMapper::SafeDownCast(mapper))
  {
    this->UpdateShaders(polyDataMapper);
    this->UpdateLineWidth(renderer);
    if (this->AppliedMarschner)
    {
      this->UpdateShadow(renderer, polyDataMapper);
    }
  }
  else
  {
    this->UpdateLineWidth(renderer);
  }
  this->UpdateUniforms(renderer);
  this->Superclass::Render(renderer, mapper);
}

void vtkHairStrandActor::UpdateShadow(vtkRenderer* renderer, vtkPolyDataMapper* mapper)
{
  vtkPolyData* input = mapper->GetInput();
  if (!input)
  {
    return;
  }
  vtkPointData* pointData = input->GetPointData();
  const vtkIdType count = input->GetNumberOfPoints();
  const bool present = pointData->GetArray(kShadowArray) == this->ShadowArray.Get() &&
    this->ShadowArray && this->ShadowArray->GetNumberOfTuples() == count;
  if (!this->ShadowArray)
  {
    this->ShadowArray = vtkSmartPointer<vtkFloatArray>::New();
    this->ShadowArray->SetName(kShadowArray);
  }
  const vtkMTimeType pointsTime = input->GetPoints() ? input->GetPoints()->GetMTime() : 0;
  if (!this->Shadows)
  {
    // The shader ignores the array then, but the attribute must exist.
    if (!present || this->ShadowsRead)
    {
      this->ShadowArray->SetNumberOfComponents(1);
      this->ShadowArray->SetNumberOfTuples(count);
      this->ShadowArray->FillValue(1.0f);
      pointData->AddArray(this->ShadowArray);
      this->ShadowArray->Modified();
      this->ShadowsRead = false;
    }
    return;
  }
  vtkHairSelfShadow* shadow = this->SelfShadow;
  if (!shadow)
  {
    vtkAlgorithm* producer = mapper->GetInputAlgorithm();
    if (!this->OwnShadow || producer != this->OwnCaster)
    {
      this->OwnShadow = vtkSmartPointer<vtkHairSelfShadow>::New();
      this->OwnShadow->AddCaster(producer);
      this->OwnCaster = producer;
    }
    shadow = this->OwnShadow;
  }
  double world[3];
  this->GetKeyLightDirection(renderer, world);
  shadow->Update(world, this->GetShadowFibreWidth(renderer, shadow));
  if (present && this->ShadowsRead && shadow == this->ShadowRead &&
    shadow->GetBuilds() == this->ShadowBuildsRead && pointsTime == this->ShadowPointsTime)
  {
    return;
  }
  shadow->Transmittances(input, this->ShadowArray);
  pointData->AddArray(this->ShadowArray);
  this->ShadowArray->Modified();
  this->ShadowRead = shadow;
  this->ShadowBuildsRead = shadow->GetBuilds();
  this->ShadowPointsTime = pointsTime;
  this->ShadowsRead = true;
  ++this->ShadowUpdates;
}

void vtkHairStrandActor::KeyLightInView(double key[3]) const
{
  const double azimuth = vtkMath::RadiansFromDegrees(this->KeyLightAzimuth);
  const double elevation = vtkMath::RadiansFromDegrees(this->KeyLightElevation);
  key[0] = std::sin(azimuth) * std::cos(elevation);
  key[1] = std::sin(elevation);
  key[2] = std::cos(azimuth) * std::cos(elevation);
}

void vtkHairStrandActor::GetKeyLightDirection(vtkRenderer* renderer, double world[3]) const
{
  // The view's rotation, transposed, applied to the light's view direction.
  double key[3];
  this->KeyLightInView(key);
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetViewTransformMatrix();
  for (int i = 0; i < 3; ++i)
  {
    world[i] = view->GetElement(0, i) * key[0] + view->GetElement(1, i) * key[1] +
      view->GetElement(2, i) * key[2];
  }
}

double vtkHairStrandActor::GetShadowFibreWidth(vtkRenderer* renderer,
  vtkHairSelfShadow* shadow) const
{
  double width = this->ShadowWidth;
  if (width <= 0.0)
  {
    // Measured at the centre of all the shadow's strands, so that the actors sharing it agree
    // (one build for all of them, not one each).
    double bounds[6];
    shadow->GetCasterBounds(bounds);
    width = this->WorldWidth > 0.0
      ? this->WorldWidth
      : this->LineWidth / PixelsPerWorldUnit(renderer, DepthOf(renderer, bounds));
  }
  // A width in 1/16 octaves: a slow dolly does not rebuild the shadow at every frame.
  return std::exp2(std::round(std::log2(std::max(width, 1e-30)) * 16.0) / 16.0);
}
