// Marschner shading's self-shadowing: the key light through the hair in front (vtkHairStrandActor
// with its own vtkHairSelfShadow, and vtkHairTiledStrands' chunks sharing one), rebuilt when the
// light turns in the world and not otherwise; the image darker where the hair is shadowed.
// These tests render: run them under xvfb-run -a -s "-screen 0 1280x1024x24 -noreset".
#include "vtkHairSelfShadow.h"
#include "OffscreenRender.h"
#include "TestScenes.h"
#include "vtkHairStrandActor.h"
#include "vtkHairStrandSource.h"
#include "vtkHairTiledStrands.h"

#include "hair/growth/Groom.h"

#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace
{
constexpr int kNodes = 6;
constexpr int kPerLayer = 101;

/// Two layers of strands along x, 2 long, 0.02 apart in y: the front one at z = +0.5 (towards
/// the camera and the light), the back one at z = −0.5; front strands in the first 32 tiles,
/// back ones in the last 32.
hair::Groom twoLayers()
{
  hair::Groom groom(kNodes, 8, 8, 16);
  for (int layer = 0; layer < 2; ++layer)
  {
    for (int i = 0; i < kPerLayer; ++i)
    {
      const std::size_t tile = static_cast<std::size_t>(layer * 32 + i % 32);
      follicle::test::addStraightStrand(groom.tile(tile),
        kNodes,
        { -1.0f, -1.0f + 0.02f * static_cast<float>(i), layer == 0 ? 0.5f : -0.5f },
        { 1, 0, 0 },
        2.0f,
        { 0.5f, 0.3f, 0.2f },
        static_cast<std::uint32_t>(tile));
    }
  }
  return groom;
}

/// The light at the camera (azimuth and elevation 0): towards +z while the camera is at +z.
void lookFrom(vtkRenderer* renderer, double z)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, z);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange();
}

/// Mean transmittance of the points of @p data with z of sign @p side.
double meanTransmittance(vtkPolyData* data, double side)
{
  vtkDataArray* shadow = data->GetPointData()->GetArray("ShadowTransmittance");
  if (!shadow || shadow->GetNumberOfTuples() != data->GetNumberOfPoints())
  {
    return -1.0;
  }
  double sum = 0.0;
  int count = 0;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    if (p[2] * side > 0.0)
    {
      sum += shadow->GetTuple1(i);
      ++count;
    }
  }
  return count > 0 ? sum / count : -1.0;
}

double meanBrightness(vtkImageData* image)
{
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!pixels || pixels->GetNumberOfTuples() == 0)
  {
    return -1.0;
  }
  double sum = 0.0;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      sum += pixels->GetComponent(i, c);
    }
  }
  return sum / static_cast<double>(pixels->GetNumberOfTuples());
}

struct Scene
{
  vtkSmartPointer<vtkHairStrandSource> source = vtkSmartPointer<vtkHairStrandSource>::New();
  vtkSmartPointer<vtkHairStrandActor> actor = vtkSmartPointer<vtkHairStrandActor>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();

  explicit Scene(const hair::Groom& groom)
  {
    source->SetGroom(&groom);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(source->GetOutputPort());
    actor->SetMapper(mapper);
    actor->SetShadingModeToMarschner();
    actor->SetKeyLightAzimuth(0.0);
    actor->SetKeyLightElevation(0.0);
    actor->SetShadowWidth(0.02); // one layer covers the light once: coverage 1
    renderer->AddActor(actor);
    lookFrom(renderer, 6.0);
    follicle::setUpOffscreen(window, 200, 200);
    window->AddRenderer(renderer);
  }
};
} // namespace

TEST(VtkHairSelfShadow, TheLayerBehindIsShadowedByTheLayerInFrontOfTheLight)
{
  const hair::Groom groom = twoLayers();
  Scene scene(groom);
  scene.window->Render();
  vtkPolyData* strands = scene.source->GetOutput();
  const double front = meanTransmittance(strands, 1.0);
  const double back = meanTransmittance(strands, -1.0);
  // Coverage 1 in front of the back layer (e^−1 = 0.37), and half of each layer's own.
  EXPECT_GT(front, 0.5);
  EXPECT_LT(back, 0.45);
  EXPECT_GT(back, 0.1);
  EXPECT_EQ(scene.actor->GetShadowUpdates(), 1);

  // The same view again: nothing is recomputed.
  scene.window->Render();
  EXPECT_EQ(scene.actor->GetShadowUpdates(), 1);

  // From behind, the light (at the camera) comes from −z: the layers swap.
  lookFrom(scene.renderer, -6.0);
  scene.window->Render();
  EXPECT_EQ(scene.actor->GetShadowUpdates(), 2);
  EXPECT_LT(meanTransmittance(strands, 1.0), 0.45);
  EXPECT_GT(meanTransmittance(strands, -1.0), 0.5);
}

TEST(VtkHairSelfShadow, ShadowsDarkenTheImageAndOffLeavesEveryNodeLit)
{
  const hair::Groom groom = twoLayers();
  Scene lit(groom);
  lit.actor->ShadowsOff();
  const vtkSmartPointer<vtkImageData> unshadowed = follicle::captureImage(lit.window);
  vtkPolyData* strands = lit.source->GetOutput();
  EXPECT_DOUBLE_EQ(meanTransmittance(strands, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(meanTransmittance(strands, -1.0), 1.0);

  Scene shadowed(groom);
  const vtkSmartPointer<vtkImageData> image = follicle::captureImage(shadowed.window);
  const double darker = meanBrightness(image);
  const double brighter = meanBrightness(unshadowed);
  EXPECT_GT(brighter, 0.0);
  EXPECT_LT(darker, 0.97 * brighter);
}

TEST(VtkHairSelfShadow, TiledChunksShareOneShadowCastByAllOfThem)
{
  const hair::Groom groom = twoLayers();
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  auto tiled = vtkSmartPointer<vtkHairTiledStrands>::New();
  vtkHairStrandActor* look = tiled->GetAppearance();
  look->SetShadingModeToMarschner();
  look->SetKeyLightAzimuth(0.0);
  look->SetKeyLightElevation(0.0);
  look->SetShadowWidth(0.02);
  tiled->SetChunkCount(8);
  tiled->SetGroom(&groom, renderer);
  tiled->AppearanceChanged();
  ASSERT_GT(tiled->GetNumberOfChunks(), 2);
  lookFrom(renderer, 6.0);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  follicle::setUpOffscreen(window, 200, 200);
  window->AddRenderer(renderer);
  window->Render();
  // One build for all the chunks, from every full chunk.
  EXPECT_EQ(tiled->GetSelfShadow()->GetBuilds(), 1);
  EXPECT_EQ(tiled->GetSelfShadow()->GetNumberOfCasters(), tiled->GetNumberOfChunks());
  // A chunk of back strands only is shadowed by the front strands of other chunks.
  bool sawBackChunk = false;
  for (int c = 0; c < tiled->GetNumberOfChunks(); ++c)
  {
    vtkPolyData* data = tiled->GetChunkSource(static_cast<std::size_t>(c), false)->GetOutput();
    if (data->GetNumberOfPoints() > 0 && meanTransmittance(data, 1.0) < 0.0)
    {
      sawBackChunk = true;
      EXPECT_LT(meanTransmittance(data, -1.0), 0.45) << "chunk " << c;
    }
  }
  EXPECT_TRUE(sawBackChunk);
  // While previewing, the shadow is kept: turning the light rebuilds nothing.
  tiled->SetPreview(true);
  lookFrom(renderer, -6.0);
  window->Render();
  EXPECT_EQ(tiled->GetSelfShadow()->GetBuilds(), 1);
  tiled->SetPreview(false);
  window->Render();
  EXPECT_EQ(tiled->GetSelfShadow()->GetBuilds(), 2);
  // The width measured from the drawn lines (the default): the chunks, each with bounds of its
  // own, still agree on one width, so one build serves them all.
  look->SetShadowWidth(0.0);
  tiled->AppearanceChanged();
  window->Render();
  EXPECT_EQ(tiled->GetSelfShadow()->GetBuilds(), 3);
  window->Render();
  EXPECT_EQ(tiled->GetSelfShadow()->GetBuilds(), 3);
}

TEST(VtkHairStrandActorTips, FineTipsFadeAndBlendWithWhatIsBehind)
{
  // One wide green strand along x on white, flat: with TipAlpha its root stays green and its tip
  // shows the white behind it (dual depth peeling), and the actor says it is translucent.
  hair::Groom groom(8, 1, 1, 16);
  follicle::test::addStraightStrand(
    groom.tile(0), 8, { -1.0f, 0.0f, 0.0f }, { 1, 0, 0 }, 2.0f, { 0, 1, 0 }, 0);
  auto source = vtkSmartPointer<vtkHairStrandSource>::New();
  source->SetGroom(&groom);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkHairStrandActor>::New();
  actor->SetMapper(mapper);
  actor->SetLineWidth(6.0);
  EXPECT_FALSE(actor->HasTranslucentPolygonalGeometry());
  actor->SetTipAlpha(0.1);
  EXPECT_TRUE(actor->HasTranslucentPolygonalGeometry());
  EXPECT_FALSE(actor->HasOpaqueGeometry());
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->SetUseDepthPeeling(1);
  renderer->AddActor(actor);
  lookFrom(renderer, 4.0);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  follicle::setUpOffscreen(window, 200, 200);
  window->AddRenderer(renderer);
  const vtkSmartPointer<vtkImageData> image = follicle::captureImage(window);
  // Along the middle row: the greenest pixel near the root (left), the tip end (right).
  const auto red = [&](int x)
  {
    int least = 255;
    for (int y = 95; y <= 105; ++y)
    {
      least = std::min(
        least, static_cast<int>(*static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0))));
    }
    return least; // green has no red; white has all of it
  };
  int root = -1;
  int tip = -1;
  for (int x = 0; x < 200; ++x)
  {
    if (red(x) < 250)
    {
      root = root < 0 ? x : root;
      tip = x;
    }
  }
  ASSERT_GT(tip - root, 50);
  EXPECT_LT(red(root + 5), 40); // opaque green at the root
  EXPECT_GT(red(tip - 2), 150); // mostly white through the faded tip
  actor->SetTipAlpha(1.0);
  const vtkSmartPointer<vtkImageData> opaque = follicle::captureImage(window);
  EXPECT_LT(*static_cast<unsigned char*>(opaque->GetScalarPointer(tip - 2, 100, 0)), 40);
}
