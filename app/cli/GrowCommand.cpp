#include "GrowCommand.h"

#include "CommandLine.h"
#include "RenderArguments.h"
#include "SurfaceSource.h"

#include "hair/analysis/Statistics.h"
#include "hair/core/Error.h"
#include "hair/growth/GrowthBudget.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include "GroomRendering.h"
#include "StrandFiles.h"

#include <CLI/CLI.hpp>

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
double millisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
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
  const hair::HairGrower grower = surface.makeGrower(style);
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
