#pragma once
/**
 * @file PathTracer.h
 * @brief A path tracer for a groom on its surface: Embree 3's round linear curves for the
 * strands, triangles for the skin, Chiang et al. 2016's fibre (HairBsdf) and a Lambertian skin,
 * lit by a rectangular area key light and an environment.
 *
 * Every path scatters up to maxDepth times (between strands, and between strands and skin),
 * with next-event estimation of the key light combined with BSDF sampling by the power
 * heuristic; the environment is reached by BSDF sampling only. Russian roulette from the fourth
 * bounce. Camera rays that miss show the background colour, not the environment.
 *
 * Deterministic: the random numbers of a sample are keyed by (seed, pixel, sample), never by
 * thread or order, so the image is the same bit for bit on any number of threads.
 *
 * Only this file's implementation includes Embree; the library hair_render links it.
 */
#include "hair/render/Camera.h"
#include "hair/style/Image.h"
#include "hair/style/Style.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace hair
{
class Groom;
struct TriangleMesh;

/// The lights: a square area light towards keyDirection and an environment.
struct PathTraceLights
{
  /// Unit, world: from the centre of the scene towards the key light.
  glm::vec3 keyDirection{ -0.6f, 0.55f, 0.58f };
  /// The key light's irradiance at the scene's centre, over π: what a white diffuse surface
  /// facing it shows.
  float keyIntensity = 1.0f;
  /// The key light's side, over the scene's bounding radius; it sits 4 radii from the centre.
  float keySize = 1.0f;
  /// Environment radiance (linear RGB) looking straight up (along `up`) and straight down;
  /// in between it is blended by the direction's height.
  glm::vec3 environmentAbove{ 0.3f };
  glm::vec3 environmentBelow{ 0.1f };
  glm::vec3 up{ 0.0f, 1.0f, 0.0f };
};

/**
 * The key light's direction for a key light @p azimuthDegrees to the right of the camera and
 * @p elevationDegrees above it (as vtkHairStrandActor's key light), in world coordinates.
 */
glm::vec3 keyLightDirection(const PinholeCamera& camera,
  double azimuthDegrees,
  double elevationDegrees);

struct PathTraceOptions
{
  int width = 800;
  int height = 800;
  int samplesPerPixel = 16;
  int maxDepth = 12; ///< scattering events per path
  /**
   * Light that reached the camera by two or more scatterings is clamped to this radiance per
   * sample (largest channel, linear; 0 = off). A small light seen through a chain of TT lobes
   * is rare and bright: without the clamp 16 samples show it as sparks in blond hair. Biased
   * (darker) only where such chains carry the light; the furnaces are run without it.
   */
  float indirectClamp = 0.0f;
  /// Offsets h across a fibre at which the key light is evaluated per hit (stratified; the
  /// fibre is thinner than a pixel, so the hit's own h is no better than any other).
  int hairOffsetSamples = 4;
  std::uint64_t seed = 1;
  int threads = 0;                             ///< 0 = all cores; the image does not depend on it
  glm::vec3 background{ 0.1f, 0.1f, 0.12f };   ///< display RGB where camera rays miss
  glm::vec3 skinColour{ 0.87f, 0.72f, 0.63f }; ///< display RGB, the skin's diffuse albedo
  bool showSurface = true;
  /// Strand width at the root in world units; 0: lineWidthPixels at the focal distance.
  float strandWidth = 0.0f;
  float lineWidthPixels = 1.0f;
  /// Optional, one per node of the groom (in its tile order): the width there, world units,
  /// replacing strandWidth × strandTaper (a thickness map's widths).
  std::vector<float> nodeWidths;
  /// The fibre: colour source, melanin, roughnesses, tilt, index, root-to-tip.
  AppearanceParameters appearance;
  /// Called now and then with the fraction done (from the rendering threads, one at a time).
  std::function<void(double)> progress;
};

/// What a render cost.
struct PathTraceStatistics
{
  std::uint64_t cameraRays = 0;
  std::uint64_t extensionRays = 0; ///< bounces
  std::uint64_t shadowRays = 0;
  double buildSeconds = 0.0;  ///< the Embree scene
  double renderSeconds = 0.0; ///< tracing and shading
  std::uint64_t rays() const { return cameraRays + extensionRays + shadowRays; }
  double raysPerSecond() const
  {
    return renderSeconds > 0.0 ? static_cast<double>(rays()) / renderSeconds : 0.0;
  }
};

/**
 * Renders @p groom on @p surface seen by @p camera under @p lights: an image of options.width
 * × options.height display RGB values in [0, 1] (sRGB-encoded, clamped), rows bottom-up as
 * hair::Image holds them.
 * @throws hair::Error for bad options (size, samples, depth, widths) or when Embree fails.
 */
Image pathTrace(const TriangleMesh& surface,
  const Groom& groom,
  const PinholeCamera& camera,
  const PathTraceLights& lights,
  const PathTraceOptions& options,
  PathTraceStatistics* statistics = nullptr);
} // namespace hair
