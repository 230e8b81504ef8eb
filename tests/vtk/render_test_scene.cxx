/**
 * @file render_test_scene.cxx
 * @brief follicle_render_test_scene OUTPUT.png [VIEW] [options]: renders the sphere test scene
 * (see TestScenes.h) with follicle::renderToPng, 400 × 400, for the image tests of vtkHairWidgets.
 *
 * Options (defaults: flat, 2 px lines, zoom 1): --shading flat|kajiya-kay, --line-width PX,
 * --world-width W, --zoom Z, --root-to-tip F, --show-volume (a tilted ellipsoid round the sphere),
 * --texture-surface (a checker map on the sphere's own UVs), --small-line-driver (emulate a
 * driver whose widest line is 1 pixel, so VTK draws wide lines with its geometry shader).
 */
#include "GroomRendering.h"
#include "SmallLineWidthWindow.h"
#include "TestScenes.h"

#include "hair/core/Error.h"
#include "hair/style/Image.h"
#include "hair/surface/BoundingVolume.h"

#include <cmath>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const auto usage = []
  {
    std::cerr << "usage: follicle_render_test_scene OUTPUT.png [front|back|left|right|top]\n"
                 "  [--shading flat|kajiya-kay] [--line-width PX] [--world-width W] [--zoom Z]\n"
                 "  [--root-to-tip F] [--show-volume] [--texture-surface] [--small-line-driver]\n";
    return 2;
  };
  if (argc < 2)
  {
    return usage();
  }
  try
  {
    follicle::RenderOptions options;
    options.width = 400;
    options.height = 400;
    options.lineWidth = 2.0;
    int next = 2;
    if (argc > 2 && argv[2][0] != '-')
    {
      options.view = argv[2];
      next = 3;
    }
    for (int i = next; i < argc; ++i)
    {
      const std::string option = argv[i];
      const bool hasValue = i + 1 < argc;
      if (option == "--show-volume")
      {
        options.showVolume = true;
      }
      else if (option == "--texture-surface")
      {
        options.textureSurface = true;
      }
      else if (option == "--small-line-driver")
      {
        follicle::test::emulateSmallMaximumLineWidth();
      }
      else if (option == "--shading" && hasValue)
      {
        const auto shading = follicle::parseStrandShading(argv[++i]);
        if (!shading)
        {
          return usage();
        }
        options.shading = *shading;
      }
      else if (option == "--line-width" && hasValue)
      {
        options.lineWidth = std::stod(argv[++i]);
      }
      else if (option == "--world-width" && hasValue)
      {
        options.worldWidth = std::stod(argv[++i]);
      }
      else if (option == "--zoom" && hasValue)
      {
        options.zoom = std::stod(argv[++i]);
      }
      else if (option == "--root-to-tip" && hasValue)
      {
        options.rootToTip = std::stod(argv[++i]);
      }
      else
      {
        return usage();
      }
    }
    const hair::TriangleMesh sphere = follicle::test::makeSphere(1.0f, 24, 48);
    const hair::Groom groom = follicle::test::makeSphereGroom(1.0f, 12, 6, 36);
    follicle::RenderExtras extras;
    // An ellipsoid around the sphere, its long axis tilted 30° up towards the front (−X), so a
    // wrong axis or radius order shows.
    hair::BoundingVolume volume;
    volume.centre = glm::vec3(0.0f, 0.1f, 0.0f);
    const float tilt = 30.0f * 3.14159265f / 180.0f;
    volume.axes = glm::mat3(glm::vec3(-std::cos(tilt), std::sin(tilt), 0.0f),
      glm::vec3(std::sin(tilt), std::cos(tilt), 0.0f),
      glm::vec3(0.0f, 0.0f, 1.0f));
    volume.radii = glm::vec3(1.5f, 1.1f, 1.1f);
    extras.volume = volume;
    // A checker of 8 × 4 squares, so the texture's orientation shows in the image.
    hair::Image checker(64, 32, 3, 0.0f);
    for (int y = 0; y < checker.height(); ++y)
    {
      for (int x = 0; x < checker.width(); ++x)
      {
        const bool odd = ((x / 8) + (y / 8)) % 2 == 1;
        checker.at(x, y, 0) = odd ? 0.9f : 0.2f;
        checker.at(x, y, 1) = odd ? 0.8f : 0.4f;
        checker.at(x, y, 2) = odd ? 0.3f : 0.7f;
      }
    }
    extras.surfaceTexture = &checker;
    extras.surfaceUVs = sphere.uvs;
    follicle::renderToPng(sphere, groom, options, argv[1], extras);
  }
  catch (const hair::Error& error)
  {
    std::cerr << "follicle_render_test_scene: " << error.what() << "\n";
    return 1;
  }
  catch (const std::exception& error)
  {
    std::cerr << "follicle_render_test_scene: " << error.what() << "\n";
    return usage();
  }
  return 0;
}
