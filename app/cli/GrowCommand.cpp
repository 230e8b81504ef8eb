#include "GrowCommand.h"

#include "CommandLine.h"
#include "SurfaceSource.h"

#include "hair/analysis/Statistics.h"
#include "hair/core/Error.h"
#include "hair/growth/GrowthBudget.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include "vtkHairRenderer.h"
#include "vtkHairStrandSource.h"

#include <CLI/CLI.hpp>
#include <vtkNew.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace follicle::cli
{
namespace
{
void writeStrands(const hair::Groom& groom, const std::string& path)
{
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  vtkNew<vtkXMLPolyDataWriter> writer;
  const std::filesystem::path temporary = hair::temporarySiblingPath(path);
  writer->SetFileName(temporary.string().c_str());
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetDataModeToBinary();
  if (writer->Write() == 0)
  {
    std::filesystem::remove(temporary);
    throw hair::Error(path + ": cannot write the strands");
  }
  hair::replaceWithTemporary(temporary, path);
}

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

/// The render options of the command line, as parsed; the style's appearance fills in what was
/// not given.
struct RenderArguments
{
  ImageSize size;
  std::string view = "front";
  double zoom = 1.0;
  double lineWidth = 1.0;
  std::optional<double> worldWidth;
  std::optional<std::string> shading;
  std::optional<double> rootToTip;
  double lightAzimuth = RenderOptions{}.lightAzimuth;
  double lightElevation = RenderOptions{}.lightElevation;
  std::optional<std::string> background;
  bool showVolume = false;
  bool textureSurface = false;
};

void addRenderOptions(CLI::App& app, RenderArguments& r)
{
  addSizeOption(app, r.size, "render size");
  addViewOption(app, r.view);
  app.add_option("--zoom", r.zoom, "camera zoom (default 1)")->check(CLI::PositiveNumber);
  app.add_option("--line-width", r.lineWidth, "strand width in pixels (default 1)")
    ->check(CLI::PositiveNumber);
  app
    .add_option("--world-width",
      r.worldWidth,
      "strand width in world units instead (thinner as the camera moves away)")
    ->check(CLI::PositiveNumber);
  app
    .add_option(
      "--shading", r.shading, "flat|kajiya-kay (default: the style's appearance, else flat)")
    ->check(CLI::Validator(
      [](const std::string& name)
      {
        return parseStrandShading(name) ? std::string()
                                        : "expects flat|kajiya-kay, got '" + name + "'";
      },
      ""));
  app
    .add_option("--root-to-tip",
      r.rootToTip,
      "0..1: darker roots, lighter tips (default: the style's, else 0)")
    ->check(CLI::Range(0.0, 1.0));
  app
    .add_option("--light-azimuth",
      r.lightAzimuth,
      "Kajiya-Kay key light, degrees right of the camera (default 40)")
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
    .add_option("--light-elevation",
      r.lightElevation,
      "Kajiya-Kay key light, degrees above the camera (default 35)")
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
}

/// Render options from the command line; the style's appearance gives the defaults.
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
  options.shading =
    appearance.shading == hair::ShadingModel::Flat ? StrandShading::Flat : StrandShading::KajiyaKay;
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

struct GrowArguments
{
  SurfaceArguments surface;
  std::optional<std::string> style;
  std::optional<std::uint64_t> seed;
  std::optional<double> time;
  int threads = 0;
  int maxStrands = static_cast<int>(hair::kMaxStrandsPerStyle);
  double maxMemoryGiB =
    static_cast<double>(hair::kDefaultGrowthMemoryLimit) / (1024.0 * 1024.0 * 1024.0);
  std::optional<std::string> out;
  std::optional<std::string> stats;
  std::optional<std::string> render;
  RenderArguments renderArguments;
  bool quiet = false;
};

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

int runGrow(const GrowArguments& a)
{
  const bool quiet = a.quiet;
  if (a.surface.sourceCount() != 1)
  {
    throw UsageError{ "give exactly one of --mesh FILE, --surface NAME and --volume FILE" };
  }
  const int threads = a.threads;
  const auto maxStrands = static_cast<double>(a.maxStrands);
  const double maxMemoryGiB = a.maxMemoryGiB;

  const auto progress = [quiet](const std::string& line)
  {
    if (!quiet)
    {
      std::cerr << "follicle-cli: " << line << '\n';
    }
  };

  const std::string& stylePath = requiredOption(a.style, "--style");
  hair::Style style = hair::loadStyle(stylePath);
  if (a.seed)
  {
    style.growth.seed = *a.seed;
  }
  style.growth.time = static_cast<float>(a.time.value_or(style.growth.time));
  const RenderOptions renderOptions = renderOptionsFor(a.renderArguments, style.appearance);

  const auto loadStart = std::chrono::steady_clock::now();
  const SurfaceSource surface = SurfaceSource::open(a.surface, quiet);
  const hair::HairGrower grower = surface.makeGrower(style);
  progress("prepared " + surface.description() + " in " +
    std::to_string(static_cast<int>(millisecondsSince(loadStart))) + " ms");

  // The strand cap and the memory estimate, before anything is grown (doc/LIMITS.md).
  const hair::GrowthBudgetResult budget = hair::checkGrowthBudget(grower,
    style,
    stylePath,
    a.out.has_value(),
    a.render.has_value(),
    static_cast<std::uint64_t>(maxMemoryGiB * 1024.0 * 1024.0 * 1024.0),
    maxStrands);
  if (budget.capped)
  {
    std::cerr << "follicle-cli: warning: " << budget.warning << '\n';
  }

  const auto growStart = std::chrono::steady_clock::now();
  const hair::Groom groom = grower.grow(threads);
  const double growMs = millisecondsSince(growStart);
  std::ostringstream grown;
  grown << "grew " << groom.strandCount() << " strands (" << groom.nodeCount() << " nodes) in "
        << growMs << " ms";
  progress(grown.str());

  if (const auto& stats = a.stats)
  {
    hair::GroomStatistics statistics = hair::computeStatistics(groom, grower);
    statistics.growMilliseconds = growMs;
    hair::writeFileAtomically(*stats, hair::statisticsToJson(statistics));
    progress("wrote statistics to " + *stats);
  }
  if (const auto& out = a.out)
  {
    writeStrands(groom, *out);
    progress("wrote strands to " + *out);
  }
  if (const auto& render = a.render)
  {
    const auto renderStart = std::chrono::steady_clock::now();
    RenderExtras extras;
    extras.volume = grower.volume();
    if (renderOptions.showVolume && !extras.volume)
    {
      progress("the style has no bounding volume: --show-volume draws nothing");
    }
    if (renderOptions.textureSurface)
    {
      extras.surfaceTexture = &grower.style().colour.image;
      extras.surfaceUVs = surfaceTextureCoordinates(grower.displayMesh(), grower.mapping());
      if (extras.surfaceUVs.empty())
      {
        progress("the surface has no texture coordinates: --texture-surface draws skin");
        extras.surfaceTexture = nullptr;
      }
    }
    renderToPng(grower.displayMesh(), groom, renderOptions, *render, extras);
    progress("rendered " + *render + " in " +
      std::to_string(static_cast<int>(millisecondsSince(renderStart))) + " ms");
  }
  return 0;
}
} // namespace

Command addGrowCommand(CLI::App& cli)
{
  auto a = std::make_shared<GrowArguments>();
  CLI::App* app = cli.add_subcommand(
    "grow", "grow a style on a mesh or parametric surface; write strands, statistics, a render");
  app->footer("usage: follicle-cli grow (--mesh FILE | --surface NAME | --volume FILE --iso VALUE) "
              "--style STYLE.json [OPTIONS]");
  addSurfaceOptions(*app, a->surface, true);
  app->add_option("--style", a->style, "the style (JSON naming its maps); required");
  addSeedOption(*app, a->seed);
  app->add_option("--time", a->time, "growth time (length += growth rate x time)")
    ->check(CLI::NonNegativeNumber);
  addThreadsOption(*app, a->threads);
  app
    ->add_option("--max-strands",
      a->maxStrands,
      "cap on map strands (default and most 10000000): denser maps are thinned")
    ->check(CLI::Range(0, static_cast<int>(hair::kMaxStrandsPerStyle)));
  app
    ->add_option("--max-memory",
      a->maxMemoryGiB,
      "refuse up front a growth estimated above GIB GiB (default 24, and never more than the "
      "machine has)")
    ->type_name("GIB")
    ->check(CLI::Range(1e-9, 1e6));
  app->add_option("--out", a->out, "write the strands as VTK polylines (.vtp)");
  app->add_option("--stats", a->stats, "write strand statistics (.json)");
  app->add_option("--render", a->render, "render the groom on the surface (.png)");
  addRenderOptions(*app, a->renderArguments);
  app->add_flag("--quiet", a->quiet, "no progress on stderr");
  return { app, [a] { return runGrow(*a); } };
}
} // namespace follicle::cli
