#pragma once
/**
 * @file RenderArguments.h
 * @brief The render options `grow --render` and `render` share, and the render itself: VTK's
 * (flat, Kajiya-Kay or Marschner lines) or the path tracer's (hair/render/PathTracer.h).
 */
#include "CommandLine.h"

#include "GroomRendering.h"

#include "hair/style/Style.h"

#include <cstdint>
#include <optional>
#include <string>

namespace hair
{
class Groom;
class HairGrower;
} // namespace hair

namespace follicle::cli
{
/// Which renderer draws the image.
enum class Renderer
{
  Vtk, ///< VTK's OpenGL lines (needs an X display)
  Path ///< the path tracer on Embree (no display needed)
};

/// The render options of a command line, as parsed; the style's appearance fills in what was
/// not given.
struct RenderArguments
{
  ImageSize size;
  std::string view; ///< empty: the surface's default view (defaultViewOf)
  double zoom = 1.0;
  double lineWidth = 1.0;
  std::optional<double> worldWidth;
  std::optional<std::string> shading;
  std::optional<double> rootToTip;
  std::optional<bool> shadows; ///< Marschner's self-shadowing; none: the style's
  double tipAlpha = 1.0;       ///< below 1: tips fade to it (depth-peeled)
  double lightAzimuth = RenderOptions{}.lightAzimuth;
  double lightElevation = RenderOptions{}.lightElevation;
  std::optional<std::string> background;
  bool showVolume = false;
  bool textureSurface = false;
  std::string renderer = "vtk";
  int samplesPerPixel = 16;
  int bounces = 12;
  std::uint64_t samplerSeed = 1;
  /// More than 1: strands drawn (and, with `grow --out`, written) as smooth Catmull-Rom curves
  /// through their nodes, this many points a segment.
  int curveSamples = 1;
};

/// Registers the render options (size, view, shading, lights, renderer, samples ...) on @p app.
void addRenderOptions(CLI::App& app, RenderArguments& arguments);

/// The view a render of @p grower's surface takes when none is given: a parametric surface's
/// defaultView(), "front" for a mesh.
std::string defaultViewOf(const hair::HairGrower& grower);

/// VTK's render options from the command line; the style's appearance gives the defaults.
RenderOptions renderOptionsFor(const RenderArguments& arguments,
  const hair::AppearanceParameters& appearance);

/**
 * Renders @p groom on @p grower's surface with the renderer the arguments name and writes the
 * PNG @p pngPath atomically. Progress and what it cost go through @p progress (one line each).
 * @throws hair::Error as renderToPng() or hair::pathTrace(), or when the file cannot be
 * written.
 */
void renderGroom(const hair::HairGrower& grower,
  const hair::Groom& groom,
  const RenderArguments& arguments,
  int threads,
  const std::string& pngPath,
  const std::function<void(const std::string&)>& progress);
} // namespace follicle::cli
