// vtkHairStrandActor: flat and Kajiya-Kay strands, the wide-line (geometry shader) path, world
// widths. These tests render: run them under xvfb-run -a -s "-screen 0 1280x1024x24 -noreset".
#include "vtkHairStrandActor.h"
#include "GroomRendering.h"
#include "OffscreenRender.h"
#include "SmallLineWidthWindow.h"
#include "TestScenes.h"
#include "vtkHairStrandSource.h"

#include <gtest/gtest.h>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkSmartPointer.h>

#include <cstdlib>
#include <iostream>

namespace
{
/// The sphere groom with every strand one colour, so that flat pixels all share one value.
hair::Groom brownSphereGroom()
{
  hair::Groom groom = follicle::test::makeSphereGroom(1.0f, 12, 6, 36);
  for (std::size_t t = 0; t < groom.tileCount(); ++t)
  {
    for (glm::vec3& colour : groom.tile(t).colours)
    {
      colour = glm::vec3(0.55f, 0.35f, 0.2f);
    }
  }
  return groom;
}

struct Rendered
{
  vtkSmartPointer<vtkImageData> image;
  bool geometryShader = false; ///< the strands' program had a geometry shader
  double renderedWidth = 0.0;
  float maximumHardwareLineWidth = 0.0f;
};

/// Strands of @p groom alone on black, 300 × 300, from the front at @p distance.
Rendered renderStrands(const hair::Groom& groom,
  int mode,
  double lineWidth,
  double worldWidth = 0.0,
  double distance = 4.0,
  bool smallLineWidthDriver = false,
  bool nodeWidths = true)
{
  auto source = vtkSmartPointer<vtkHairStrandSource>::New();
  source->SetGroom(&groom);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkHairStrandActor>::New();
  actor->SetMapper(mapper);
  actor->SetShadingMode(mode);
  actor->SetLineWidth(lineWidth);
  actor->SetWorldWidth(worldWidth);
  actor->SetNodeWidths(nodeWidths);

  Rendered result;
  auto onShader = vtkSmartPointer<vtkCallbackCommand>::New();
  onShader->SetClientData(&result);
  onShader->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* program = static_cast<vtkShaderProgram*>(callData);
      const std::string gs = program->GetGeometryShader()->GetSource();
      static_cast<Rendered*>(clientData)->geometryShader = !gs.empty();
      if (std::getenv("FOLLICLE_DUMP_SHADERS"))
      {
        std::cout << "=== VS\n"
                  << program->GetVertexShader()->GetSource() << "\n=== GS\n"
                  << gs << "\n=== FS\n"
                  << program->GetFragmentShader()->GetSource() << "\n";
      }
    });
  mapper->AddObserver(vtkCommand::UpdateShaderEvent, onShader);

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.3, 0.0);
  camera->SetPosition(-distance, 0.3, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange();
  vtkSmartPointer<vtkRenderWindow> window = smallLineWidthDriver
    ? vtkSmartPointer<vtkRenderWindow>(vtkSmartPointer<vtkFollicleSmallLineWidthWindow>::New())
    : vtkSmartPointer<vtkRenderWindow>::New();
  follicle::setUpOffscreen(window, 300, 300);
  window->AddRenderer(renderer);
  result.image = follicle::captureImage(window);
  result.renderedWidth = actor->GetRenderedLineWidth();
  if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window))
  {
    result.maximumHardwareLineWidth = gl->GetMaximumHardwareLineWidth();
  }
  return result;
}

struct Stats
{
  int hairPixels = 0;
  int maxSum = 0;       ///< brightest pixel, as R + G + B
  int minSum = 765;     ///< darkest hair pixel
  double meanSum = 0.0; ///< mean R + G + B over hair pixels
};

Stats stats(vtkImageData* image)
{
  Stats s;
  int dims[3];
  image->GetDimensions(dims);
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer());
  long total = 0;
  for (int i = 0; i < dims[0] * dims[1]; ++i)
  {
    const int sum = p[3 * i] + p[3 * i + 1] + p[3 * i + 2];
    if (sum > 0)
    {
      ++s.hairPixels;
      total += sum;
      s.maxSum = std::max(s.maxSum, sum);
      s.minSum = std::min(s.minSum, sum);
    }
  }
  s.meanSum = s.hairPixels > 0 ? static_cast<double>(total) / s.hairPixels : 0.0;
  return s;
}

int differingPixels(vtkImageData* a, vtkImageData* b)
{
  int dims[3];
  a->GetDimensions(dims);
  const auto* p = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* q = static_cast<const unsigned char*>(b->GetScalarPointer());
  int count = 0;
  for (int i = 0; i < 3 * dims[0] * dims[1]; i += 3)
  {
    count += (p[i] != q[i] || p[i + 1] != q[i + 1] || p[i + 2] != q[i + 2]) ? 1 : 0;
  }
  return count;
}
} // namespace

TEST(VtkHairStrandActor, KajiyaKayDiffersFromFlatAndHasHighlights)
{
  const hair::Groom groom = brownSphereGroom();
  const Rendered flat = renderStrands(groom, vtkHairStrandActor::Flat, 2.0);
  const Rendered lit = renderStrands(groom, vtkHairStrandActor::KajiyaKay, 2.0);
  const Stats flatStats = stats(flat.image);
  const Stats litStats = stats(lit.image);
  ASSERT_GT(flatStats.hairPixels, 1000);
  // Flat strands are their colour exactly: (0.55, 0.35, 0.2) → 140 + 89 + 51.
  EXPECT_NEAR(flatStats.maxSum, 280, 3);
  EXPECT_GT(differingPixels(flat.image, lit.image), flatStats.hairPixels / 2);
  // Specular highlights: brighter than any flat pixel of the same strands, clearly.
  EXPECT_GT(litStats.maxSum, flatStats.maxSum + 60);
  // And shading, not just a brighter copy: the brightest is well above the mean.
  EXPECT_GT(litStats.maxSum, litStats.meanSum + 60);
}

TEST(VtkHairStrandActor, WideLinesGoThroughTheGeometryShaderAndStayLit)
{
  const hair::Groom groom = brownSphereGroom();
  // llvmpipe draws 20-pixel lines itself; a driver whose maximum is 1 pixel makes VTK insert
  // its geometry shader, which must carry our varyings (SmallLineWidthWindow.h).
  const Rendered hardware = renderStrands(groom, vtkHairStrandActor::KajiyaKay, 20.0);
  const Rendered narrow = renderStrands(groom, vtkHairStrandActor::KajiyaKay, 1.0, 0.0, 4.0, true);
  const Rendered quads = renderStrands(groom, vtkHairStrandActor::KajiyaKay, 20.0, 0.0, 4.0, true);
  std::cout << "llvmpipe maximum hardware line width: " << hardware.maximumHardwareLineWidth
            << "\n";
  EXPECT_EQ(quads.maximumHardwareLineWidth, 1.0f);
  EXPECT_FALSE(narrow.geometryShader);
  EXPECT_TRUE(quads.geometryShader);
  EXPECT_EQ(hardware.geometryShader, hardware.maximumHardwareLineWidth < 20.0f);
  const Stats narrowStats = stats(narrow.image);
  const Stats quadStats = stats(quads.image);
  const Stats hardwareStats = stats(hardware.image);
  EXPECT_GT(quadStats.hairPixels, 3 * narrowStats.hairPixels);
  // Varyings lost in the geometry shader arrive as zeros (a zero tangent is shaded side on,
  // a zero position looks straight down the view): the strands would look flat. Lit: the
  // same highlights and mean as the driver's own wide lines.
  EXPECT_GT(quadStats.maxSum, 280 + 60);
  EXPECT_NEAR(quadStats.maxSum, hardwareStats.maxSum, 30);
  EXPECT_NEAR(quadStats.meanSum, hardwareStats.meanSum, 0.1 * hardwareStats.meanSum);
  EXPECT_NEAR(quadStats.hairPixels, hardwareStats.hairPixels, 0.1 * hardwareStats.hairPixels);
}

TEST(VtkHairStrandActor, WorldWidthThinsWithDistance)
{
  const hair::Groom groom = brownSphereGroom();
  const Rendered nearView = renderStrands(groom, vtkHairStrandActor::Flat, 1.0, 0.04, 4.0);
  const Rendered farView = renderStrands(groom, vtkHairStrandActor::Flat, 1.0, 0.04, 8.0);
  // About 300 px over 2 · 4 · tan(15°) world units: the strands' centre is a little off the
  // focal point, so not exactly.
  EXPECT_NEAR(nearView.renderedWidth, 0.04 * 300.0 / (8.0 * std::tan(15.0 * M_PI / 180.0)), 0.4);
  EXPECT_NEAR(farView.renderedWidth, 0.5 * nearView.renderedWidth, 0.3);
  // Twice as far: strands half as long and half as wide, a quarter of the pixels; a fixed
  // pixel width would give about half.
  const double ratio = static_cast<double>(stats(farView.image).hairPixels) /
    static_cast<double>(stats(nearView.image).hairPixels);
  EXPECT_LT(ratio, 0.35);
  EXPECT_GT(ratio, 0.15);
}

// A thickness map's widths (issue 15): strands whose widths are all 0.04 cover about what one
// world width of 0.04 does, in either shading mode and through the geometry shader; tapered to
// a quarter at the tips they cover less; with NodeWidths off the widths are ignored, exactly.
TEST(VtkHairStrandActor, NodeWidthsDrawEachNodeAsWideAsItAsks)
{
  const hair::Groom plain = brownSphereGroom();
  hair::Groom uniform = plain;
  hair::Groom tapered = plain;
  for (std::size_t t = 0; t < plain.tileCount(); ++t)
  {
    uniform.tile(t).widths.assign(plain.tile(t).strandCount(), glm::vec2(0.04f, 1.0f));
    tapered.tile(t).widths.assign(plain.tile(t).strandCount(), glm::vec2(0.04f, 0.25f));
  }
  for (const int mode : { vtkHairStrandActor::Flat, vtkHairStrandActor::KajiyaKay })
  {
    const Rendered world = renderStrands(plain, mode, 1.0, 0.04);
    const Rendered own = renderStrands(uniform, mode, 1.0);
    const Rendered taper = renderStrands(tapered, mode, 1.0);
    EXPECT_TRUE(own.geometryShader);
    const double worldPixels = stats(world.image).hairPixels;
    const double ownPixels = stats(own.image).hairPixels;
    const double taperPixels = stats(taper.image).hairPixels;
    EXPECT_GT(worldPixels, 1000.0);
    EXPECT_NEAR(ownPixels / worldPixels, 1.0, 0.15) << "mode " << mode;
    // Root to a quarter, linear: about 5/8 of the area of untapered strands.
    EXPECT_LT(taperPixels / ownPixels, 0.8) << "mode " << mode;
    EXPECT_GT(taperPixels / ownPixels, 0.45) << "mode " << mode;
    // Lit or flat, the ribbons keep the strands' colour (varyings pass the geometry shader).
    EXPECT_GT(stats(own.image).meanSum, 0.5 * stats(world.image).meanSum) << "mode " << mode;
    const Rendered off = renderStrands(uniform, mode, 1.0, 0.0, 4.0, false, false);
    const Rendered line = renderStrands(plain, mode, 1.0);
    EXPECT_EQ(differingPixels(off.image, line.image), 0) << "mode " << mode;
  }
}

TEST(VtkHairStrandActor, RootToTipDarkensRootsInFlatMode)
{
  const hair::Groom groom = brownSphereGroom();
  const hair::TriangleMesh noSurface;
  follicle::RenderOptions options;
  options.width = 300;
  options.height = 300;
  options.background = { 0.0, 0.0, 0.0 };
  options.lineWidth = 2.0;
  const Stats plain = stats(follicle::renderToImage(noSurface, groom, options));
  options.rootToTip = 1.0;
  const Stats varied = stats(follicle::renderToImage(noSurface, groom, options));
  EXPECT_NEAR(plain.meanSum, 280, 3);
  EXPECT_GE(plain.minSum, 277);
  // Tips lighten above the colour, roots darken below it.
  EXPECT_GT(varied.maxSum, plain.maxSum + 40);
  EXPECT_LT(varied.minSum, plain.minSum - 80);
}

TEST(VtkHairStrandActor, PixelsPerWorldUnitFollowsTheCamera)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderWindow> window = follicle::makeOffscreenWindow(200, 400);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetViewAngle(90.0);
  EXPECT_NEAR(vtkHairStrandActor::PixelsPerWorldUnit(renderer, 2.0), 400.0 / 4.0, 1e-9);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(5.0);
  EXPECT_NEAR(vtkHairStrandActor::PixelsPerWorldUnit(renderer, 2.0), 400.0 / 10.0, 1e-9);
}
