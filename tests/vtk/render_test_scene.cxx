/**
 * @file render_test_scene.cxx
 * @brief follicle_render_test_scene OUTPUT.png [VIEW]: renders the sphere test scene (see
 * TestScenes.h) with follicle::renderToPng, 400 × 400, for the image tests of vtk_widgets.
 */
#include "TestScenes.h"
#include "vtkHairRenderer.h"

#include "hair/Error.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2 && argc != 3)
  {
    std::cerr << "usage: follicle_render_test_scene OUTPUT.png [front|back|left|right|top]\n";
    return 2;
  }
  try
  {
    follicle::RenderOptions options;
    options.width = 400;
    options.height = 400;
    options.view = argc == 3 ? argv[2] : "front";
    options.lineWidth = 2.0;
    const hair::TriangleMesh sphere = follicle::test::makeSphere(1.0f, 24, 48);
    const hair::Groom groom = follicle::test::makeSphereGroom(1.0f, 12, 6, 36);
    follicle::renderToPng(sphere, groom, options, argv[1]);
  }
  catch (const hair::Error& error)
  {
    std::cerr << "follicle_render_test_scene: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
