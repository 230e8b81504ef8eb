#include "GrowCommand.h"

#include "CommandLine.h"
#include "FrameSequence.h"
#include "RenderArguments.h"
#include "SurfaceSource.h"

#include "hair/analysis/Statistics.h"
#include "hair/core/Error.h"
#include "hair/growth/GrowthBudget.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/StrandIO.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include "FileExtension.h"
#include "GroomRendering.h"
#include "MeshFiles.h"
#include "StrandFiles.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

namespace follicle::cli
{
namespace
{
double millisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

/// `grow --frames`: each frame's pose grown from the same pores, its files numbered.
int growFrames(const GrowArguments& a,
  const hair::Style& style,
  const SurfaceSource& surface,
  hair::HairGrower& grower,
  const std::function<void(const std::string&)>& progress)
{
  if (!a.surface.mesh)
  {
    throw UsageError{ "--frames needs --mesh REST: the rest pose the frames share topology with" };
  }
  const AnimationFrames frames(*a.frames);
  // One frame may write names without a number; several need one. Checked before the first
  // frame grows.
  const auto name = [&frames](const std::string& pattern, int frame, const std::string& option)
  {
    return frames.size() == 1 && pattern.find('%') == std::string::npos
      ? pattern
      : numberedPath(pattern, frame, option);
  };
  // --out name.usda without a frame number: one layer, its points time-sampled.
  const bool oneLayer =
    a.out && lowerExtension(*a.out) == ".usda" && a.out->find('%') == std::string::npos;
  for (const auto& [option, value] : { std::pair{ "--out", oneLayer ? std::nullopt : a.out },
         std::pair{ "--stats", a.stats },
         std::pair{ "--render", a.render } })
  {
    if (value)
    {
      (void)name(*value, 0, option);
    }
  }
  const FrameBinding binding(follicle::readMeshFile(*a.surface.mesh), surface.mesh());
  // Export widths from the rest pose's size: the same in every frame, as the strands' are.
  hair::StrandWriteOptions options = resolveExportOptions(
    a.exportArguments, style.exports, hair::pointsDiagonal(grower.displayMesh().positions));
  options.curveSamples = a.renderArguments.curveSamples;
  std::vector<std::string> written;
  std::optional<hair::UsdaAnimationWriter> layer;
  if (oneLayer)
  {
    layer.emplace(*a.out, static_cast<int>(frames.size()), a.fps, options);
  }
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    const auto frameStart = std::chrono::steady_clock::now();
    const int number = static_cast<int>(i);
    grower.setPose(binding.pose(frames.surface(i)));
    const double poseMs = millisecondsSince(frameStart);
    const auto growStart = std::chrono::steady_clock::now();
    const hair::Groom groom = grower.grow(a.threads);
    const double growMs = millisecondsSince(growStart);
    std::ostringstream line;
    line << "frame " << i + 1 << "/" << frames.size() << " (" << frames.name(i)
         << "): pose and collision surface in " << static_cast<int>(poseMs) << " ms, grew "
         << groom.strandCount() << " strands in " << growMs << " ms";
    progress(line.str());
    if (a.stats)
    {
      hair::GroomStatistics statistics = hair::computeStatistics(groom, grower);
      statistics.growMilliseconds = growMs;
      hair::writeFileAtomically(
        name(*a.stats, number, "--stats"), hair::statisticsToJson(statistics));
    }
    if (layer)
    {
      layer->addFrame(groom);
    }
    else if (a.out)
    {
      const std::string out = name(*a.out, number, "--out");
      writeStrandFile(groom, out, options);
      written.push_back(std::filesystem::path(out).filename().string());
    }
    if (a.render)
    {
      const std::string render = name(*a.render, number, "--render");
      renderGroom(grower, groom, a.renderArguments, a.threads, render, progress);
    }
  }
  if (layer)
  {
    layer->finish();
    progress(
      "wrote " + std::to_string(frames.size()) + " frames of strands, time-sampled, to " + *a.out);
  }
  if (a.out && lowerExtension(*a.out) == ".vtp" && a.out->find('%') != std::string::npos)
  {
    // ParaView plays the frames from one index beside them: strands_%04d.vtp → strands.pvd.
    std::string stem = *a.out;
    const std::size_t percent = stem.find('%');
    const std::size_t d = stem.find('d', percent);
    stem.erase(percent, d - percent + 1);
    std::filesystem::path index(stem);
    std::string base = index.stem().string();
    while (!base.empty() && (base.back() == '_' || base.back() == '-' || base.back() == '.'))
    {
      base.pop_back();
    }
    index.replace_filename((base.empty() ? std::string("strands") : base) + ".pvd");
    writeCollection(index.string(), written);
    progress("wrote " + std::to_string(frames.size()) + " frames of strands, indexed by " +
      index.string());
  }
  return 0;
}
} // namespace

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

  if (const auto& out = a.out)
  {
    checkStrandWritePath(*out); // before any work: a typo must not cost a growth
  }
  const std::string& stylePath = requiredOption(a.style, "--style");
  hair::Style style = hair::loadStyle(stylePath);
  if (a.seed)
  {
    style.growth.seed = *a.seed;
  }
  style.growth.time = static_cast<float>(a.time.value_or(style.growth.time));
  if (a.mapping)
  {
    // The names the option accepts (checked when parsed), as a style file spells them.
    const std::pair<const char*, hair::MappingKind> kinds[] = {
      { "cylindrical", hair::MappingKind::Cylindrical },
      { "spherical", hair::MappingKind::Spherical },
      { "uv", hair::MappingKind::ExplicitUV },
      { "parametric", hair::MappingKind::Parametric },
      { "atlas", hair::MappingKind::Atlas },
    };
    for (const auto& [name, kind] : kinds)
    {
      if (*a.mapping == name)
      {
        style.mapping.kind = kind;
      }
    }
  }

  const auto loadStart = std::chrono::steady_clock::now();
  const SurfaceSource surface = SurfaceSource::open(a.surface, quiet, &style);
  hair::HairGrower grower = surface.makeGrower(style);
  progress("prepared " + surface.description() + " in " +
    std::to_string(static_cast<int>(millisecondsSince(loadStart))) + " ms");
  if (grower.atlasComputed())
  {
    if (style.atlas)
    {
      std::cerr << "follicle-cli: warning: " << stylePath << ": its atlas (" << style.atlasFile
                << ") was made for another surface or other parameters; made a new one, on which "
                   "its maps do not line up\n";
    }
    progress("made an atlas of " + std::to_string(grower.atlas()->charts) + " charts");
  }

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

  if (a.frames)
  {
    return growFrames(a, style, surface, grower, progress);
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
    statistics.surfaceJson = surface.parametersJson();
    hair::writeFileAtomically(*stats, hair::statisticsToJson(statistics));
    progress("wrote statistics to " + *stats);
  }
  if (const auto& out = a.out)
  {
    const hair::TriangleMesh& mesh = grower.displayMesh();
    hair::StrandWriteOptions options =
      resolveExportOptions(a.exportArguments, style.exports, hair::pointsDiagonal(mesh.positions));
    options.curveSamples = a.renderArguments.curveSamples;
    writeStrandFile(groom, *out, options);
    progress("wrote strands to " + *out);
  }
  if (const auto& render = a.render)
  {
    const auto renderStart = std::chrono::steady_clock::now();
    renderGroom(grower, groom, a.renderArguments, threads, *render, progress);
    progress("rendered " + *render + " in " +
      std::to_string(static_cast<int>(millisecondsSince(renderStart))) + " ms");
  }
  return 0;
}

void addGrowInputOptions(CLI::App& app, GrowArguments& arguments)
{
  GrowArguments* a = &arguments;
  addSurfaceOptions(app, a->surface, true);
  app.add_option("--style", a->style, "the style (JSON naming its maps); required");
  app
    .add_option("--mapping",
      a->mapping,
      "overrides the style's mapping kind (atlas: the style's atlas when it fits the surface, "
      "else a new one)")
    ->check(CLI::IsMember({ "cylindrical", "spherical", "uv", "parametric", "atlas" }));
  addSeedOption(app, a->seed);
  app.add_option("--time", a->time, "growth time (length += growth rate x time)")
    ->check(CLI::NonNegativeNumber);
  addThreadsOption(app, a->threads);
  app
    .add_option("--max-strands",
      a->maxStrands,
      "cap on map strands (default and most 10000000): denser maps are thinned")
    ->check(CLI::Range(0, static_cast<int>(hair::kMaxStrandsPerStyle)));
  app
    .add_option("--max-memory",
      a->maxMemoryGiB,
      "refuse up front a growth estimated above GIB GiB (default 24, and never more than the "
      "machine has)")
    ->type_name("GIB")
    ->check(CLI::Range(1e-9, 1e6));
}

Command addGrowCommand(CLI::App& cli)
{
  auto a = std::make_shared<GrowArguments>();
  CLI::App* app = cli.add_subcommand(
    "grow", "grow a style on a mesh or parametric surface; write strands, statistics, a render");
  app->footer("usage: follicle-cli grow (--mesh FILE | --surface NAME | --volume FILE --iso VALUE) "
              "--style STYLE.json [OPTIONS]");
  addGrowInputOptions(*app, *a);
  app->add_option("--frames",
    a->frames,
    "an animation of --mesh: frame files of its topology (a glob, \"frames/head_*.obj\", sorted "
    "by name, or a .pvd time series), each grown from the same pores; --out, --stats, --render "
    "then name numbered files "
    "(strands_%04d.vtp; .vtp frames get a .pvd index), or --out anim.usda one USD layer with "
    "the points time-sampled");
  app->add_option("--fps", a->fps, "frames per second of --frames in a .usda layer (default 24)")
    ->check(CLI::PositiveNumber);
  app->add_option("--out",
    a->out,
    "write the strands: .vtp (VTK polylines, every array), .hair (cyHair), .obj (polylines) or "
    ".usda (USD BasisCurves)");
  addExportOptions(*app, a->exportArguments);
  app->add_option("--stats", a->stats, "write strand statistics (.json)");
  app->add_option("--render", a->render, "render the groom on the surface (.png)");
  addRenderOptions(*app, a->renderArguments);
  app->add_flag("--quiet", a->quiet, "no progress on stderr");
  return { app, [a] { return runGrow(*a); } };
}
} // namespace follicle::cli
