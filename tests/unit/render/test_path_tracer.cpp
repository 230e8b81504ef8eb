// The path tracer against what can be known without it: furnaces (a white fibre or a diffuse
// plane under a uniform environment), the irradiance of the key light, and determinism.
#include "hair/core/Error.h"
#include "hair/growth/Groom.h"
#include "hair/render/Camera.h"
#include "hair/render/HairBsdf.h"
#include "hair/render/PathTracer.h"
#include "hair/surface/ParametricSurface.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

namespace
{
/// A tuft: @p count straight strands of 8 nodes hanging down from a row along z.
hair::Groom tuft(int count, const glm::vec3& colour)
{
  hair::Groom groom(8, 1, 1, 16);
  hair::StrandTile& tile = groom.tile(0);
  for (int s = 0; s < count; ++s)
  {
    const float z = -0.5f + static_cast<float>(s) / static_cast<float>(count - 1);
    const float x = 0.03f * std::sin(37.0f * static_cast<float>(s));
    for (int k = 0; k < 8; ++k)
    {
      const float y = 0.5f - static_cast<float>(k) / 7.0f;
      tile.nodes.emplace_back(x + 0.02f * y * y, y, z);
    }
    tile.colours.push_back(colour);
    tile.texels.push_back(static_cast<std::uint32_t>(s));
    tile.lengths.push_back(1.0f);
  }
  return groom;
}

/// A square in the plane y = 0, side 2 · @p half, facing +y.
hair::TriangleMesh plane(float half)
{
  hair::TriangleMesh mesh;
  mesh.positions = {
    { -half, 0, -half }, { half, 0, -half }, { half, 0, half }, { -half, 0, half }
  };
  mesh.normals.assign(4, glm::vec3(0, 1, 0));
  mesh.faces = { { 0, 2, 1 }, { 0, 3, 2 } };
  return mesh;
}

hair::PinholeCamera lookingAt(const glm::vec3& from, const glm::vec3& up, float angle)
{
  hair::PinholeCamera camera;
  camera.position = from;
  camera.focalPoint = glm::vec3(0.0f);
  camera.up = up;
  camera.viewAngleDegrees = angle;
  return camera;
}

double meanLinear(const hair::Image& image, int channel)
{
  double sum = 0.0;
  for (int y = 0; y < image.height(); ++y)
  {
    for (int x = 0; x < image.width(); ++x)
    {
      sum += hair::linearFromSrgb(glm::vec3(image.at(x, y, channel))).x;
    }
  }
  return sum / (image.width() * image.height());
}

TEST(PathTracer, WhiteFibresInAUniformEnvironmentVanish)
{
  // The furnace: fibres that absorb nothing, lit by a uniform environment and nothing else,
  // scatter it on unchanged however often the light bounces between them, so the image is the
  // environment everywhere — strands and background (set to the same radiance) alike.
  const hair::Groom groom = tuft(60, glm::vec3(1.0f));
  const hair::TriangleMesh none;
  hair::PathTraceLights lights;
  lights.keyIntensity = 0.0f;
  lights.environmentAbove = glm::vec3(0.5f);
  lights.environmentBelow = glm::vec3(0.5f);
  hair::PathTraceOptions options;
  options.width = 40;
  options.height = 40;
  options.samplesPerPixel = 64;
  options.maxDepth = 256;
  options.indirectClamp = 0.0f; // unbiased
  options.strandWidth = 0.03f;  // strands overlap: paths scatter between many of them
  options.background = hair::srgbFromLinear(glm::vec3(0.5f));
  const hair::PinholeCamera camera = lookingAt({ 3, 0, 0 }, { 0, 1, 0 }, 25.0f);
  hair::PathTraceStatistics statistics;
  const hair::Image white = hair::pathTrace(none, groom, camera, lights, options, &statistics);
  EXPECT_NEAR(meanLinear(white, 0), 0.5, 0.005);
  EXPECT_NEAR(meanLinear(white, 2), 0.5, 0.005);
  // Most paths met a fibre (the check is not of the background alone) and bounced on.
  EXPECT_GT(statistics.extensionRays, statistics.cameraRays);

  // Absorbing fibres darken it: the furnace could fail.
  const hair::Image brown =
    hair::pathTrace(none, tuft(60, glm::vec3(0.4f, 0.25f, 0.1f)), camera, lights, options);
  EXPECT_LT(meanLinear(brown, 2), 0.45);
}

TEST(PathTracer, DiffusePlaneReflectsAlbedoTimesEnvironment)
{
  // A Lambertian plane filling the view under a uniform sky: radiance ρ L everywhere.
  const hair::TriangleMesh ground = plane(10.0f);
  const hair::Groom noHair(8, 1, 1, 16);
  hair::PathTraceLights lights;
  lights.keyIntensity = 0.0f;
  lights.environmentAbove = glm::vec3(0.8f);
  lights.environmentBelow = glm::vec3(0.8f);
  hair::PathTraceOptions options;
  options.width = 24;
  options.height = 24;
  options.samplesPerPixel = 64;
  options.skinColour = hair::srgbFromLinear(glm::vec3(0.5f, 0.25f, 0.125f));
  const hair::PinholeCamera camera = lookingAt({ 0, 2, 0.01f }, { 0, 0, 1 }, 30.0f);
  const hair::Image image = hair::pathTrace(ground, noHair, camera, lights, options);
  EXPECT_NEAR(meanLinear(image, 0), 0.5 * 0.8, 0.004);
  EXPECT_NEAR(meanLinear(image, 1), 0.25 * 0.8, 0.003);
  EXPECT_NEAR(meanLinear(image, 2), 0.125 * 0.8, 0.002);
}

TEST(PathTracer, KeyLightGivesItsIrradiance)
{
  // A small key light straight above a diffuse plane: E = π × intensity at the centre, so the
  // plane there shows albedo × intensity (next-event estimation and MIS with BSDF sampling).
  const hair::TriangleMesh ground = plane(0.5f);
  const hair::Groom noHair(8, 1, 1, 16);
  hair::PathTraceLights lights;
  lights.keyIntensity = 0.7f;
  lights.keySize = 0.1f;
  lights.keyDirection = glm::vec3(0, 1, 0);
  lights.environmentAbove = glm::vec3(0.0f);
  lights.environmentBelow = glm::vec3(0.0f);
  hair::PathTraceOptions options;
  options.width = 8;
  options.height = 8;
  options.samplesPerPixel = 256;
  options.skinColour = hair::srgbFromLinear(glm::vec3(0.6f));
  // A narrow view of the plane's centre, from slightly off the light's axis.
  const hair::PinholeCamera camera = lookingAt({ 0.3f, 2.0f, 0.0f }, { 0, 0, 1 }, 2.0f);
  const hair::Image image = hair::pathTrace(ground, noHair, camera, lights, options);
  // The light is 4 bounding radii away: points a little off the centre see it at a slant.
  EXPECT_NEAR(meanLinear(image, 1), 0.6 * 0.7, 0.01);
}

TEST(PathTracer, MelaninDarkensAndReddens)
{
  // The same lit tuft with more eumelanin is darker, and its blue falls faster than its red.
  const hair::Groom groom = tuft(80, glm::vec3(1.0f));
  hair::PathTraceOptions options;
  options.width = 32;
  options.height = 32;
  options.samplesPerPixel = 16;
  options.strandWidth = 0.02f;
  options.background = glm::vec3(0.0f);
  options.appearance.colourSource = hair::FibreColourSource::Melanin;
  const hair::PinholeCamera camera = lookingAt({ 3, 0, 0 }, { 0, 1, 0 }, 25.0f);
  hair::PathTraceLights lights;
  lights.keyDirection = glm::normalize(glm::vec3(1.0f, 0.3f, 0.5f));
  lights.environmentAbove = glm::vec3(0.2f);
  lights.environmentBelow = glm::vec3(0.2f);
  std::array<glm::dvec3, 3> means{};
  const std::array<float, 3> eumelanin{ 0.3f, 1.3f, 8.0f };
  for (std::size_t i = 0; i < eumelanin.size(); ++i)
  {
    options.appearance.eumelanin = eumelanin[i];
    options.appearance.pheomelanin = 0.0f;
    const hair::Image image = hair::pathTrace({}, groom, camera, lights, options);
    means[i] = { meanLinear(image, 0), meanLinear(image, 1), meanLinear(image, 2) };
  }
  EXPECT_GT(means[0].y, 1.5 * means[1].y);
  EXPECT_GT(means[1].y, 1.5 * means[2].y);
  EXPECT_GT(means[1].x / means[1].z, means[0].x / means[0].z);
  EXPECT_GT(means[1].x, means[1].z); // brown: more red than blue
}

TEST(PathTracer, SameImageOnAnyThreadCountAndSeedMatters)
{
  const hair::Groom groom = tuft(40, glm::vec3(0.5f, 0.3f, 0.15f));
  const hair::TriangleMesh ground = plane(1.0f);
  hair::PathTraceOptions options;
  options.width = 48;
  options.height = 40;
  options.samplesPerPixel = 4;
  options.strandWidth = 0.01f;
  const hair::PinholeCamera camera = lookingAt({ 2.5f, 0.5f, 1.0f }, { 0, 1, 0 }, 40.0f);
  const hair::PathTraceLights lights;
  options.threads = 1;
  const hair::Image one = hair::pathTrace(ground, groom, camera, lights, options);
  options.threads = 2;
  const hair::Image two = hair::pathTrace(ground, groom, camera, lights, options);
  options.threads = 5;
  const hair::Image five = hair::pathTrace(ground, groom, camera, lights, options);
  EXPECT_TRUE(one == two);
  EXPECT_TRUE(one == five);
  options.seed = 2;
  const hair::Image other = hair::pathTrace(ground, groom, camera, lights, options);
  EXPECT_FALSE(one == other);
}

TEST(PathTracer, ProgressReachesTheEnd)
{
  const hair::Groom groom = tuft(10, glm::vec3(0.5f));
  hair::PathTraceOptions options;
  options.width = 64;
  options.height = 64;
  options.samplesPerPixel = 1;
  double last = 0.0;
  int calls = 0;
  options.progress = [&](double fraction)
  {
    EXPECT_GT(fraction, last);
    last = fraction;
    ++calls;
  };
  hair::pathTrace(hair::TriangleMesh{},
    groom,
    lookingAt({ 3, 0, 0 }, { 0, 1, 0 }, 30.0f),
    hair::PathTraceLights{},
    options);
  EXPECT_EQ(last, 1.0);
  EXPECT_GT(calls, 4);
}

TEST(PathTracer, RefusesBadOptions)
{
  const hair::Groom groom = tuft(4, glm::vec3(0.5f));
  hair::PathTraceOptions options;
  options.samplesPerPixel = 0;
  const auto render = [&]
  {
    hair::pathTrace(hair::TriangleMesh{},
      groom,
      lookingAt({ 3, 0, 0 }, { 0, 1, 0 }, 30.0f),
      hair::PathTraceLights{},
      options);
  };
  EXPECT_THROW(render(), hair::Error);
  options.samplesPerPixel = 1;
  options.nodeWidths = { 0.1f, 0.2f }; // not one per node
  EXPECT_THROW(render(), hair::Error);
}

TEST(Camera, FramesTheBoxAsVtkDoes)
{
  // VTK's ResetCamera: the bounding sphere (radius half the diagonal) just fits 30°.
  const hair::PinholeCamera camera =
    hair::frameBox({ -1, -2, -3 }, { 1, 2, 3 }, hair::viewDirection("front"), 2.0, 800, 800);
  const float radius = 0.5f * std::sqrt(4.0f + 16.0f + 36.0f);
  const float distance = radius / std::sin(15.0f * 3.14159265f / 180.0f);
  EXPECT_NEAR(camera.position.x, -distance, 1e-4f);
  EXPECT_NEAR(camera.position.y, 0.0f, 1e-6f);
  EXPECT_FLOAT_EQ(camera.viewAngleDegrees, 15.0f);
  EXPECT_EQ(camera.up, glm::vec3(0, 1, 0));
  EXPECT_THROW(hair::viewDirection("sideways"), hair::Error);
}

TEST(Camera, EachParametricSurfaceHasADefaultViewThatShowsItsShape)
{
  // "oblique": from the front, 35° above, with an up orthogonal to the view.
  const hair::ViewDirection oblique = hair::viewDirection("oblique");
  EXPECT_NEAR(glm::length(oblique.towardsCamera), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(oblique.towardsCamera, oblique.up), 0.0f, 1e-6f);
  EXPECT_LT(oblique.towardsCamera.x, 0.0f); // the front side
  EXPECT_NEAR(std::asin(oblique.towardsCamera.y) * 180.0f / 3.14159265f, 35.0f, 1e-4f);
  EXPECT_GT(oblique.up.y, 0.0f);
  for (const char* name : { "sphere", "ellipsoid", "cylinder", "torus" })
  {
    const auto surface = hair::makeParametricSurface(name);
    const hair::ViewDirection view = hair::viewDirection(surface->defaultView());
    // The torus's and the cylinder's axis is Y: seen from a direction at least 30° off their
    // equatorial plane, the ring is no longer a band, the tube no longer a rectangle.
    const float elevation = std::asin(std::abs(view.towardsCamera.y)) * 180.0f / 3.14159265f;
    if (std::string(name) == "torus" || std::string(name) == "cylinder")
    {
      EXPECT_GE(elevation, 30.0f) << name;
      EXPECT_LE(elevation, 60.0f) << name << ": seen from above, its side does not show";
    }
    else
    {
      EXPECT_EQ(surface->defaultView(), "front") << name;
    }
  }
}
} // namespace
