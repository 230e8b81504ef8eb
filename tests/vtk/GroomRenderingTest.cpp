#include "GroomRendering.h"
#include "CameraViews.h"
#include "TestScenes.h"

#include "hair/core/Error.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cmath>
#include <filesystem>

// These tests render: run them under xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" (see
// tests/vtk/CMakeLists.txt). Without a display renderToImage throws and they fail saying so.
namespace
{
std::filesystem::path outputPath(const std::string& name)
{
  const std::filesystem::path dir = FOLLICLE_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  return dir / name;
}

glm::ivec3 pixel(vtkImageData* image, int x, int y)
{
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
  return { p[0], p[1], p[2] };
}

glm::ivec3 toBytes(const std::array<double, 3>& colour)
{
  return { static_cast<int>(colour[0] * 255.0 + 0.5),
    static_cast<int>(colour[1] * 255.0 + 0.5),
    static_cast<int>(colour[2] * 255.0 + 0.5) };
}

bool near(glm::ivec3 a, glm::ivec3 b, int tolerance = 2)
{
  return std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance &&
    std::abs(a.z - b.z) <= tolerance;
}
} // namespace

TEST(VtkHairRenderer, WritesPngOfTheRequestedSize)
{
  const hair::TriangleMesh sphere = follicle::test::makeSphere(1.0f, 16, 32);
  const hair::Groom groom = follicle::test::makeSphereGroom(1.0f, 8, 3, 12);
  follicle::RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.background = { 0.0, 0.0, 1.0 };
  const std::filesystem::path png = outputPath("renderer_size.png");
  std::filesystem::remove(png);
  follicle::renderToPng(sphere, groom, options, png.string());
  ASSERT_TRUE(std::filesystem::exists(png));

  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetFileName(png.string().c_str());
  reader->Update();
  int size[3];
  reader->GetOutput()->GetDimensions(size);
  EXPECT_EQ(size[0], 320);
  EXPECT_EQ(size[1], 240);
  // The sphere fills the centre; the corner shows the background.
  vtkImageData* image = reader->GetOutput();
  EXPECT_FALSE(near(pixel(image, 160, 120), toBytes(options.background)));
  EXPECT_TRUE(near(pixel(image, 2, 2), toBytes(options.background)));
  // No temporary left behind.
  for (const auto& entry : std::filesystem::directory_iterator(png.parent_path()))
  {
    EXPECT_EQ(entry.path().filename().string().find("renderer_size.tmp"), std::string::npos);
  }
}

TEST(VtkHairRenderer, SurfaceIsShadedSkinAndStrandsKeepTheirColour)
{
  const hair::TriangleMesh sphere = follicle::test::makeSphere(1.0f, 16, 32);
  hair::Groom groom(2, 1, 1, 16);
  // One wide strand, pure green, across the middle of the front view and in front of the
  // sphere (the camera is on the −X side).
  follicle::test::addStraightStrand(
    groom.tile(0), 2, { -1.5f, 0.0f, -0.8f }, { 0, 0, 1 }, 1.6f, { 0, 1, 0 }, 0);
  follicle::RenderOptions options;
  options.width = 200;
  options.height = 200;
  options.lineWidth = 5.0;
  options.background = { 0.0, 0.0, 0.0 };
  vtkSmartPointer<vtkImageData> image = follicle::renderToImage(sphere, groom, options);
  int size[3];
  image->GetDimensions(size);
  ASSERT_EQ(size[0], 200);
  ASSERT_EQ(size[1], 200);
  // The strand is unlit: exactly its colour.
  EXPECT_EQ(pixel(image, 100, 100), glm::ivec3(0, 255, 0));
  // Just above it: lit skin, reddish like the skin colour and brighter than black.
  const glm::ivec3 skin = pixel(image, 100, 130);
  EXPECT_GT(skin.x, skin.z);
  EXPECT_GT(skin.x, 60);

  options.showSurface = false;
  image = follicle::renderToImage(sphere, groom, options);
  EXPECT_EQ(pixel(image, 100, 130), glm::ivec3(0, 0, 0)) << "surface hidden";
}

TEST(VtkHairRenderer, EveryViewSeesTheSphere)
{
  const hair::TriangleMesh sphere = follicle::test::makeSphere(1.0f, 12, 24);
  const hair::Groom groom;
  for (const char* view : { "front", "back", "left", "right", "top", "oblique" })
  {
    follicle::RenderOptions options;
    options.width = 64;
    options.height = 64;
    options.view = view;
    options.zoom = 3.0;
    options.background = { 1.0, 1.0, 1.0 };
    vtkSmartPointer<vtkImageData> image = follicle::renderToImage(sphere, groom, options);
    EXPECT_FALSE(near(pixel(image, 32, 32), glm::ivec3(255, 255, 255))) << view;
    // Zoomed in three times, the sphere covers the corners too; unzoomed it does not reach the
    // middle of the left edge.
    EXPECT_FALSE(near(pixel(image, 4, 4), glm::ivec3(255, 255, 255))) << view;
    options.zoom = 1.0;
    image = follicle::renderToImage(sphere, groom, options);
    EXPECT_TRUE(near(pixel(image, 2, 32), glm::ivec3(255, 255, 255))) << view;
  }
}

TEST(VtkHairRenderer, NamedViewsAreLibhairs)
{
  // CameraViews repeats hair/render/Camera.h's views for VTK (this module does not link the
  // path tracer's library); both must give the same camera. The numbers: libhair's oblique
  // view is (-cos 35°, sin 35°, 0) with up (sin 35°, cos 35°, 0).
  const double e = 35.0 * 3.14159265358979 / 180.0;
  const follicle::ViewDirection oblique = follicle::viewDirection("oblique");
  EXPECT_NEAR(oblique.towardsCamera[0], -std::cos(e), 1e-12);
  EXPECT_NEAR(oblique.towardsCamera[1], std::sin(e), 1e-12);
  EXPECT_NEAR(oblique.towardsCamera[2], 0.0, 1e-12);
  EXPECT_NEAR(oblique.up[0], std::sin(e), 1e-12);
  EXPECT_NEAR(oblique.up[1], std::cos(e), 1e-12);
  const follicle::ViewDirection top = follicle::viewDirection("top");
  EXPECT_EQ(top.towardsCamera, (std::array<double, 3>{ 0, 1, 0 }));
  EXPECT_THROW(follicle::viewDirection("sideways"), hair::Error);
}

TEST(VtkHairRenderer, EmptySceneIsBackground)
{
  follicle::RenderOptions options;
  options.width = 16;
  options.height = 16;
  options.background = { 0.0, 1.0, 0.0 };
  vtkSmartPointer<vtkImageData> image =
    follicle::renderToImage(hair::TriangleMesh{}, hair::Groom{}, options);
  EXPECT_EQ(pixel(image, 8, 8), glm::ivec3(0, 255, 0));
}

TEST(VtkHairRenderer, BadOptionsThrow)
{
  const hair::TriangleMesh sphere = follicle::test::makeSphere(1.0f, 4, 8);
  const hair::Groom groom;
  const auto renderWith = [&](auto change)
  {
    follicle::RenderOptions options;
    options.width = 16;
    options.height = 16;
    change(options);
    follicle::renderToImage(sphere, groom, options);
  };
  EXPECT_THROW(renderWith([](follicle::RenderOptions& o) { o.width = 0; }), hair::Error);
  EXPECT_THROW(renderWith([](follicle::RenderOptions& o) { o.height = -3; }), hair::Error);
  EXPECT_THROW(renderWith([](follicle::RenderOptions& o) { o.view = "sideways"; }), hair::Error);
  EXPECT_THROW(renderWith([](follicle::RenderOptions& o) { o.zoom = 0.0; }), hair::Error);
  EXPECT_THROW(renderWith([](follicle::RenderOptions& o) { o.lineWidth = -1.0; }), hair::Error);
}

TEST(VtkHairRenderer, UnwritablePathThrows)
{
  const hair::TriangleMesh sphere = follicle::test::makeSphere(1.0f, 4, 8);
  follicle::RenderOptions options;
  options.width = 16;
  options.height = 16;
  EXPECT_THROW(follicle::renderToPng(
                 sphere, hair::Groom{}, options, outputPath("no_such_folder/out.png").string()),
    hair::Error);
}

TEST(VtkHairRenderer, MarschnerHairShadowsTheSkinOnTheKeyLightsSide)
{
  // A sheet of green strands beside the sphere on the key light's side (the light 90° to the
  // camera's right, +Z here, the camera being on the −X side): the sphere's skin behind the
  // sheet is darker with shadows than without, and as lit as before when they are off.
  const hair::TriangleMesh sphere = follicle::test::makeSphere(1.0f, 24, 48);
  hair::Groom groom(4, 1, 1, 16);
  for (int i = 0; i <= 200; ++i)
  {
    follicle::test::addStraightStrand(groom.tile(0),
      4,
      { -1.0f + 0.01f * static_cast<float>(i), -1.2f, 1.4f },
      { 0, 1, 0 },
      2.4f,
      { 0, 0.8f, 0 },
      0);
  }
  follicle::RenderOptions options;
  options.width = 200;
  options.height = 200;
  options.background = { 0.0, 0.0, 0.0 };
  options.shading = follicle::StrandShading::Marschner;
  options.lightAzimuth = 90.0;
  options.lightElevation = 0.0;
  const auto meanSkin = [](vtkImageData* image)
  {
    // Skin is reddish; the strands are green and the background black.
    double sum = 0.0;
    int count = 0;
    for (int y = 0; y < 200; ++y)
    {
      for (int x = 0; x < 200; ++x)
      {
        const glm::ivec3 p = pixel(image, x, y);
        if (p.x > p.y + 20 && p.x > 30)
        {
          sum += p.x;
          ++count;
        }
      }
    }
    return count > 500 ? sum / count : -1.0;
  };
  options.fibre.shadows = false;
  const double unshadowed = meanSkin(follicle::renderToImage(sphere, groom, options));
  options.fibre.shadows = true;
  const double shadowed = meanSkin(follicle::renderToImage(sphere, groom, options));
  ASSERT_GT(unshadowed, 0.0);
  EXPECT_LT(shadowed, 0.95 * unshadowed);
  // Kajiya-Kay has no shadows: the skin as Marschner without them.
  options.shading = follicle::StrandShading::KajiyaKay;
  EXPECT_NEAR(meanSkin(follicle::renderToImage(sphere, groom, options)), unshadowed, 0.5);
}
