// A lit swatch of hair, path traced: the image test of hair/render/PathTracer.h.
//   follicle_path_trace_swatch OUTPUT.png [melanin|blond] [SAMPLES_PER_PIXEL (32)]
// 2400 wavy strands hang from a dark clamp, bowed towards the camera, lit from the upper right;
// brown (eumelanin 1.3) or blond (eumelanin 0.3). The image must show hair: a white primary
// highlight (R) where the strands face the key light, a tinted secondary one (TRT) below it, and
// depth from self-shadowing and multiple scattering.
#include "hair/core/Error.h"
#include "hair/growth/Groom.h"
#include "hair/io/ImageIO.h"
#include "hair/render/Camera.h"
#include "hair/render/PathTracer.h"
#include "hair/surface/TriangleMesh.h"

#include <cmath>
#include <iostream>
#include <numbers>
#include <string>

namespace
{
hair::Groom swatch()
{
  constexpr int kStrands = 2400;
  constexpr int kNodes = 24;
  hair::Groom groom(kNodes, 1, 1, 16);
  hair::StrandTile& tile = groom.tile(0);
  const float pi = std::numbers::pi_v<float>;
  for (int s = 0; s < kStrands; ++s)
  {
    // A low-discrepancy spread of roots over the clamp's underside.
    const float u = std::fmod(0.5f + static_cast<float>(s) * 0.6180339887f, 1.0f);
    const float v = (static_cast<float>(s) + 0.5f) / kStrands;
    const float x0 = -0.35f + 0.7f * v;
    const float z0 = -0.04f + 0.08f * u;
    const float phase = 2.0f * pi * std::fmod(static_cast<float>(s) * 0.7548776662f, 1.0f);
    const float length = 1.0f + 0.08f * std::sin(13.0f * static_cast<float>(s));
    for (int k = 0; k < kNodes; ++k)
    {
      const float t = static_cast<float>(k) / (kNodes - 1);
      // Hanging down, the lock narrowing a little towards the tips, with a gentle wave.
      const float x = x0 * (1.0f - 0.25f * t) + 0.025f * t * std::sin(5.0f * pi * t + phase);
      // Bowed towards the camera, so that the highlights lie in bands across the lock.
      const float z = z0 + 0.3f * std::sin(pi * t) + 0.01f * std::cos(4.0f * pi * t + phase);
      tile.nodes.emplace_back(x, 0.5f - length * t, z);
    }
    tile.colours.emplace_back(0.3f, 0.2f, 0.12f);
    tile.texels.push_back(static_cast<std::uint32_t>(s));
    tile.lengths.push_back(length);
  }
  return groom;
}

/// The clamp the swatch hangs from: a box above the roots.
hair::TriangleMesh clamp()
{
  hair::TriangleMesh mesh;
  const glm::vec3 low(-0.42f, 0.5f, -0.08f);
  const glm::vec3 high(0.42f, 0.6f, 0.08f);
  for (int i = 0; i < 8; ++i)
  {
    mesh.positions.emplace_back(
      (i & 1) != 0 ? high.x : low.x, (i & 2) != 0 ? high.y : low.y, (i & 4) != 0 ? high.z : low.z);
  }
  mesh.faces = { { 0, 2, 1 },
    { 1, 2, 3 },
    { 4, 5, 6 },
    { 5, 7, 6 },
    { 0, 1, 4 },
    { 1, 5, 4 },
    { 2, 6, 3 },
    { 3, 6, 7 },
    { 0, 4, 2 },
    { 2, 4, 6 },
    { 1, 3, 5 },
    { 3, 7, 5 } };
  return mesh;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 2 || argc > 4)
  {
    std::cerr << "usage: follicle_path_trace_swatch OUTPUT.png [melanin|blond] [SPP]\n";
    return 2;
  }
  const std::string kind = argc >= 3 ? argv[2] : "melanin";
  try
  {
    const hair::Groom groom = swatch();
    const hair::TriangleMesh box = clamp();
    hair::PinholeCamera camera;
    camera.position = { 0.0f, 0.0f, 3.2f };
    camera.focalPoint = { 0.0f, 0.0f, 0.0f };
    camera.up = { 0.0f, 1.0f, 0.0f };
    camera.viewAngleDegrees = 25.0f;
    hair::PathTraceLights lights;
    lights.keyDirection = hair::keyLightDirection(camera, 50.0, 30.0);
    lights.keyIntensity = 1.5f;
    hair::PathTraceOptions options;
    options.width = 128;
    options.height = 128;
    options.samplesPerPixel = argc > 3 ? std::stoi(argv[3]) : 32;
    options.strandWidth = 0.004f;
    options.skinColour = { 0.15f, 0.15f, 0.17f };
    options.appearance.colourSource = hair::FibreColourSource::Melanin;
    options.appearance.eumelanin = kind == "blond" ? 0.3f : 1.3f;
    options.appearance.pheomelanin = kind == "blond" ? 0.1f : 0.2f;
    options.appearance.longitudinalRoughness = 0.25f;
    options.appearance.azimuthalRoughness = 0.3f;
    options.appearance.cuticleTilt = 3.0f;
    hair::PathTraceStatistics statistics;
    const hair::Image image = hair::pathTrace(box, groom, camera, lights, options, &statistics);
    hair::writeImage(image, argv[1], hair::PixelEncoding::UInt8);
    std::cerr << "swatch: " << statistics.rays() << " rays in " << statistics.renderSeconds
              << " s\n";
    return 0;
  }
  catch (const hair::Error& e)
  {
    std::cerr << "follicle_path_trace_swatch: " << e.what() << '\n';
    return 1;
  }
}
