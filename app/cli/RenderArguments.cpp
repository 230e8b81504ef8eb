#include "RenderArguments.h"

#include "hair/core/Error.h"
#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"
#include "hair/growth/SmoothStrands.h"
#include "hair/io/ImageIO.h"
#include "hair/io/StrandIO.h"
#include "hair/render/Camera.h"
#include "hair/render/PathTracer.h"

#include "SurfaceTexture.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace follicle::cli
{
namespace
{
/// "R,G,B" with each in [0, 1]; nothing otherwise.
std::optional<std::array<double, 3>> parseBackground(const std::string& text)
{
  std::array<double, 3> rgb{};
  std::istringstream in(text);
  char comma1 = 0;
  char comma2 = 0;
  in >> rgb[0] >> comma1 >> rgb[1] >> comma2 >> rgb[2];
  const bool ok = in && comma1 == ',' && comma2 == ',' && (in >> std::ws).eof() &&
    std::all_of(rgb.begin(), rgb.end(), [](double c) { return c >= 0.0 && c <= 1.0; });
  return ok ? std::optional(rgb) : std::nullopt;
}

glm::vec3 toVec3(const std::array<double, 3>& c)
{
  return { static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]) };
}

/// The box VTK's camera frames: the surface (when drawn), the strands and the volume (when
/// drawn).
void drawnBounds(const hair::HairGrower& grower,
  const hair::Groom& groom,
  const RenderOptions& options,
  glm::vec3& low,
  glm::vec3& high)
{
  low = glm::vec3(std::numeric_limits<float>::max());
  high = glm::vec3(-std::numeric_limits<float>::max());
  const auto add = [&](const glm::vec3& p)
  {
    low = glm::min(low, p);
    high = glm::max(high, p);
  };
  const hair::TriangleMesh& mesh = grower.displayMesh();
  if (options.showSurface && !mesh.faces.empty())
  {
    for (const glm::vec3& p : mesh.positions)
    {
      add(p);
    }
  }
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (const glm::vec3& p : tile.nodes)
    {
      add(p);
    }
  }
}

void pathTraceToPng(const hair::HairGrower& grower,
  const hair::Groom& groom,
  const RenderArguments& a,
  int threads,
  const std::string& pngPath,
  const std::function<void(const std::string&)>& progress)
{
  const hair::AppearanceParameters& style = grower.style().appearance;
  RenderOptions view = renderOptionsFor(a, style);
  if (view.view.empty())
  {
    view.view = defaultViewOf(grower);
  }
  if (view.showVolume)
  {
    progress("the path tracer does not draw the bounding volume (--show-volume)");
  }
  if (view.textureSurface)
  {
    progress("the path tracer draws skin, not the colour map (--texture-surface)");
  }
  glm::vec3 low;
  glm::vec3 high;
  drawnBounds(grower, groom, view, low, high);
  const hair::PinholeCamera camera =
    hair::frameBox(low, high, hair::viewDirection(view.view), view.zoom, view.width, view.height);

  hair::PathTraceLights lights;
  lights.keyDirection = hair::keyLightDirection(camera, view.lightAzimuth, view.lightElevation);
  lights.up = camera.up;
  hair::PathTraceOptions options;
  options.width = view.width;
  options.height = view.height;
  options.samplesPerPixel = a.samplesPerPixel;
  options.maxDepth = a.bounces;
  options.seed = a.samplerSeed;
  options.threads = threads;
  options.background = toVec3(view.background);
  options.skinColour = toVec3(view.skinColour);
  options.showSurface = view.showSurface;
  options.strandWidth = static_cast<float>(view.worldWidth);
  options.lineWidthPixels = static_cast<float>(view.lineWidth);
  // A thickness map's widths, node by node (its strands' root widths and tapers); strands
  // without (single strands) take --world-width, else the map's widest root.
  bool thickness = false;
  float widest = 0.0f;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    thickness = thickness || (tile.strandCount() > 0 && tile.widths.size() == tile.strandCount());
    for (const glm::vec2& w : tile.widths)
    {
      widest = std::max(widest, w.x);
    }
  }
  if (thickness)
  {
    hair::StrandWriteOptions widths;
    widths.rootWidth = options.strandWidth > 0.0f ? options.strandWidth : widest;
    widths.tipWidth = widths.rootWidth;
    options.nodeWidths = hair::strandNodeWidths(groom, widths);
  }
  options.appearance = style;
  options.appearance.rootToTip = static_cast<float>(view.rootToTip);
  const auto start = std::chrono::steady_clock::now();
  int reported = 0;
  options.progress = [&](double fraction)
  {
    const int tenths = static_cast<int>(fraction * 10.0);
    if (tenths > reported)
    {
      reported = tenths;
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::ostringstream line;
      line << "path tracing " << 10 * tenths << " % (" << std::fixed << std::setprecision(1)
           << seconds << " s)";
      progress(line.str());
    }
  };
  hair::PathTraceStatistics statistics;
  const hair::Image image =
    hair::pathTrace(grower.displayMesh(), groom, camera, lights, options, &statistics);
  hair::writeImage(image, pngPath, hair::PixelEncoding::UInt8);
  std::ostringstream line;
  line << std::fixed << std::setprecision(2) << "path traced " << options.width << "x"
       << options.height << " at " << options.samplesPerPixel << " spp in "
       << statistics.renderSeconds << " s (scene built in " << statistics.buildSeconds
       << " s): " << statistics.rays() << " rays, " << std::setprecision(3)
       << statistics.raysPerSecond() / 1e6 << " M rays/s, " << std::setprecision(2)
       << statistics.renderSeconds / options.samplesPerPixel << " s per sample per pixel";
  progress(line.str());
}
} // namespace

void addRenderOptions(CLI::App& app, RenderArguments& r)
{
  addSizeOption(app, r.size, "render size");
  addViewOption(app, r.view);
  app.add_option("--zoom", r.zoom, "camera zoom (default 1)")->check(CLI::PositiveNumber);
  app
    .add_option("--curve-samples",
      r.curveSamples,
      "draw strands as smooth Catmull-Rom curves through their nodes, N points a segment "
      "(default 1: the polylines as grown); grow --out writes them too (USD: cubic curves)")
    ->check(CLI::Range(1, hair::kMaxCurveSamples));
  app.add_option("--line-width", r.lineWidth, "strand width in pixels (default 1)")
    ->check(CLI::PositiveNumber);
  app
    .add_option("--world-width",
      r.worldWidth,
      "strand width in world units instead (thinner as the camera moves away)")
    ->check(CLI::PositiveNumber);
  app
    .add_option("--shading",
      r.shading,
      "flat|kajiya-kay|marschner (default: the style's appearance, else flat)")
    ->check(CLI::Validator(
      [](const std::string& name)
      {
        return parseStrandShading(name) ? std::string()
                                        : "expects flat|kajiya-kay|marschner, got '" + name + "'";
      },
      ""));
  app.add_option("--shadows",
    r.shadows,
    "on|off: Marschner shading's self-shadowing from the key light (default: the style's)");
  app
    .add_option("--tip-alpha",
      r.tipAlpha,
      "0..1: strand tips fade to this opacity over their last 40 %, blended in any order by depth "
      "peeling (default 1: opaque; VTK's renderer)")
    ->check(CLI::Range(0.0, 1.0));
  app
    .add_option("--root-to-tip",
      r.rootToTip,
      "0..1: darker roots, lighter tips (default: the style's, else 0)")
    ->check(CLI::Range(0.0, 1.0));
  app
    .add_option(
      "--light-azimuth", r.lightAzimuth, "key light, degrees right of the camera (default 40)")
    ->check(CLI::Validator(
      [](const std::string& text)
      {
        double value = 0.0;
        return CLI::detail::lexical_cast(text, value) && std::isfinite(value)
          ? std::string()
          : "expects a finite number of degrees, got '" + text + "'";
      },
      ""));
  app
    .add_option(
      "--light-elevation", r.lightElevation, "key light, degrees above the camera (default 35)")
    ->check(CLI::Range(-90.0, 90.0));
  app
    .add_option(
      "--background", r.background, "background colour, each in [0, 1] (default 0.1,0.1,0.12)")
    ->type_name("R,G,B")
    ->check(CLI::Validator(
      [](const std::string& text)
      {
        return parseBackground(text) ? std::string()
                                     : "expects R,G,B with each in [0, 1], got '" + text + "'";
      },
      ""));
  app.add_flag(
    "--show-volume", r.showVolume, "draw the style's bounding volume as a translucent wireframe");
  app.add_flag("--texture-surface",
    r.textureSurface,
    "paint the colour map on the surface (a preview: seams may smear)");
  app
    .add_option("--renderer",
      r.renderer,
      "vtk (OpenGL lines, the default) or path (path traced with the style's fibre)")
    ->check(CLI::IsMember({ "vtk", "path" }));
  app.add_option("--spp", r.samplesPerPixel, "path tracer: samples per pixel (default 16)")
    ->check(CLI::Range(1, 65536));
  app
    .add_option("--bounces", r.bounces, "path tracer: most scattering events per path (default 12)")
    ->check(CLI::Range(1, 1024));
  app
    .add_option("--sampler-seed",
      r.samplerSeed,
      "path tracer: seed of its random numbers (default 1); the same seed, the same image")
    ->check(CLI::Range(std::uint64_t{ 0 }, std::uint64_t{ 2147483647 }));
}

std::string defaultViewOf(const hair::HairGrower& grower)
{
  const hair::ParametricSurface* surface = grower.parametricSurface();
  return surface != nullptr ? surface->defaultView() : std::string("front");
}

RenderOptions renderOptionsFor(const RenderArguments& r,
  const hair::AppearanceParameters& appearance)
{
  RenderOptions options;
  options.width = r.size.width;
  options.height = r.size.height;
  options.view = r.view;
  options.zoom = r.zoom;
  options.lineWidth = r.lineWidth;
  options.worldWidth = r.worldWidth.value_or(0.0);
  options.shading = shadingOf(appearance);
  options.fibre = appearance;
  options.tipAlpha = r.tipAlpha;
  if (r.shadows)
  {
    options.fibre.shadows = *r.shadows;
  }
  if (r.shading)
  {
    options.shading = *parseStrandShading(*r.shading);
  }
  options.rootToTip = r.rootToTip.value_or(appearance.rootToTip);
  options.lightAzimuth = r.lightAzimuth;
  options.lightElevation = r.lightElevation;
  if (r.background)
  {
    options.background = *parseBackground(*r.background);
  }
  options.showVolume = r.showVolume;
  options.textureSurface = r.textureSurface;
  return options;
}

void renderGroom(const hair::HairGrower& grower,
  const hair::Groom& groom,
  const RenderArguments& arguments,
  int threads,
  const std::string& pngPath,
  const std::function<void(const std::string&)>& progress)
{
  if (arguments.curveSamples > 1)
  {
    RenderArguments polylines = arguments;
    polylines.curveSamples = 1;
    renderGroom(grower,
      hair::smoothGroom(groom, arguments.curveSamples),
      polylines,
      threads,
      pngPath,
      progress);
    return;
  }
  if (arguments.renderer == "path")
  {
    pathTraceToPng(grower, groom, arguments, threads, pngPath, progress);
    return;
  }
  RenderOptions options = renderOptionsFor(arguments, grower.style().appearance);
  if (options.view.empty())
  {
    options.view = defaultViewOf(grower);
  }
  RenderExtras extras;
  extras.volume = grower.volume();
  if (options.showVolume && !extras.volume)
  {
    progress("the style has no bounding volume: --show-volume draws nothing");
  }
  if (options.textureSurface)
  {
    extras.surfaceTexture = &grower.style().colour.image;
    extras.surfaceUVs = surfaceTextureCoordinates(grower.displayMesh(), grower.mapping());
    if (extras.surfaceUVs.empty())
    {
      progress("the surface has no texture coordinates: --texture-surface draws skin");
      extras.surfaceTexture = nullptr;
    }
  }
  renderToPng(grower.displayMesh(), groom, options, pngPath, extras);
}
} // namespace follicle::cli
