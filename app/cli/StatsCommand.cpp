#include "StatsCommand.h"

#include "CommandLine.h"
#include "ExportArguments.h"
#include "SurfaceSource.h"

#include "hair/analysis/Statistics.h"
#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include "HeatMap.h"
#include "StatisticsPlots.h"
#include "StrandFiles.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>

namespace follicle::cli
{
namespace
{
struct StatsArguments
{
  SurfaceArguments surface;
  std::optional<std::string> style;
  std::optional<std::string> strands;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> densityMode;
  std::optional<double> maxDensity;
  int threads = 0;
  std::optional<std::string> json;
  std::optional<std::string> csv;
  std::optional<std::string> strandsCsv;
  std::optional<std::string> plots;
  std::optional<std::string> densityHeatmap;
  std::optional<std::string> exportPath;
  ExportArguments exportArguments;
  int bins = 20;
  bool quiet = false;
};

int runStats(const StatsArguments& a)
{
  const bool quiet = a.quiet;
  const int threads = a.threads;
  const int bins = a.bins;
  if (a.surface.sourceCount() + (a.strands ? 1 : 0) != 1)
  {
    throw UsageError{ "give exactly one of --mesh FILE, --surface NAME and --strands FILE" };
  }
  const auto progress = [quiet](const std::string& line)
  {
    if (!quiet)
    {
      std::cerr << "follicle-cli: " << line << '\n';
    }
  };
  if (const auto& path = a.exportPath)
  {
    checkStrandWritePath(*path); // before any work
  }

  hair::GroomStatistics statistics;
  hair::Groom groom;
  hair::StrandTable table;
  hair::ExportParameters exportSettings;
  float modelDiagonal = 0.0f;
  std::vector<float> fileWidths; ///< per node, from a strand file that has them
  if (const auto& strands = a.strands)
  {
    if (a.style || a.densityHeatmap)
    {
      throw UsageError{
        "--style and --density-heatmap need a surface (--mesh or --surface), not --strands"
      };
    }
    hair::StrandData data = readStrandFile(*strands);
    groom = std::move(data.groom);
    fileWidths = std::move(data.widths);
    statistics = hair::computeStrandStatistics(groom, bins);
    if (a.strandsCsv)
    {
      table = hair::computeStrandTable(groom, nullptr, threads);
    }
    if (data.units)
    {
      exportSettings.units = *data.units;
    }
    if (data.up)
    {
      exportSettings.up = *data.up;
    }
    modelDiagonal = hair::groomDiagonal(groom);
    progress("read " + std::to_string(groom.strandCount()) + " strands from " + *strands);
    if (data.resampledStrands > 0 || data.droppedStrands > 0)
    {
      progress(std::to_string(data.resampledStrands) +
        " strands resampled by arc length to the most points of any, " +
        std::to_string(data.droppedStrands) + " strands of fewer than two points left out");
    }
  }
  else
  {
    if (!a.style)
    {
      throw UsageError{ "--style is required with --mesh or --surface" };
    }
    hair::Style style = hair::loadStyle(*a.style);
    if (a.seed)
    {
      style.growth.seed = *a.seed;
    }
    if (const auto& mode = a.densityMode)
    {
      style.growth.densityMode =
        *mode == "per_area" ? hair::DensityMode::PerArea : hair::DensityMode::PerTexel;
    }
    if (a.maxDensity)
    {
      style.growth.maxDensity = static_cast<float>(*a.maxDensity);
    }
    const SurfaceSource surface = SurfaceSource::open(a.surface, quiet, &style);
    const hair::HairGrower grower = surface.makeGrower(style);
    const auto start = std::chrono::steady_clock::now();
    groom = grower.grow(threads);
    const double growMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    hair::StatisticsOptions options;
    options.bins = bins;
    options.threads = threads;
    options.faceDensity = a.densityHeatmap.has_value();
    statistics = hair::computeStatistics(groom, grower, options);
    statistics.growMilliseconds = growMs;
    statistics.surfaceJson = surface.parametersJson();
    if (a.strandsCsv)
    {
      table = hair::computeStrandTable(groom, &grower, threads);
    }
    exportSettings = style.exports;
    modelDiagonal = hair::pointsDiagonal(grower.displayMesh().positions);
    progress("grew " + std::to_string(groom.strandCount()) + " strands on " +
      surface.description() + "; density RMSE " + std::to_string(statistics.density.rmseRelative));
    if (const auto& path = a.densityHeatmap)
    {
      std::vector<float> values(statistics.density.faceRatio.size());
      for (std::size_t f = 0; f < values.size(); ++f)
      {
        const float r = statistics.density.faceRatio[f];
        values[f] = r > 0.0f ? std::log2(r) : (r == 0.0f ? -3.0f : r); // NaN stays NaN
      }
      HeatMapScale scale;
      scale.range = { -1.0, 1.0 };
      scale.diverging = true;
      scale.title = "log2 density\n(achieved/requested)";
      renderHeatMapToPng(grower.displayMesh(), values, scale, HeatMapOptions{}, *path);
    }
  }

  const hair::StrandWriteOptions writeOptions =
    resolveExportOptions(a.exportArguments, exportSettings, modelDiagonal);
  const std::string json = hair::statisticsToJson(statistics);
  if (const auto& path = a.json)
  {
    hair::writeFileAtomically(*path, json);
  }
  else if (!a.csv && !a.strandsCsv)
  {
    std::cout << json;
  }
  if (const auto& path = a.csv)
  {
    hair::writeFileAtomically(*path, hair::statisticsToCsv(statistics));
  }
  if (const auto& path = a.strandsCsv)
  {
    // Widths: the file's own, else what an export would write.
    const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
    for (std::size_t s = 0; s < table.width.size(); ++s)
    {
      table.width[s] =
        fileWidths.size() == table.width.size() * n ? fileWidths[s * n] : writeOptions.rootWidth;
    }
    hair::writeFileAtomically(*path, hair::strandTableToCsv(table));
    progress("wrote " + std::to_string(table.length.size()) + " strand rows to " + *path);
  }
  // A failed output never stops the others: each failure is reported, the rest written, and
  // the exit status says something failed.
  int status = 0;
  if (const auto& folder = a.plots)
  {
    try
    {
      for (const std::string& written : writeStatisticsPlots(statistics, *folder))
      {
        progress("wrote " + written);
      }
    }
    catch (const hair::Error& e)
    {
      std::cerr << "follicle-cli: error: the plots were not written: " << e.what() << '\n';
      status = 1;
    }
  }
  if (const auto& path = a.exportPath)
  {
    try
    {
      writeStrandFile(groom, *path, writeOptions);
      progress("wrote strands to " + *path);
    }
    catch (const hair::Error& e)
    {
      std::cerr << "follicle-cli: error: " << e.what() << '\n';
      status = 1;
    }
  }
  return status;
}
} // namespace

Command addStatsCommand(CLI::App& cli)
{
  auto a = std::make_shared<StatsArguments>();
  CLI::App* app = cli.add_subcommand(
    "stats", "strand statistics (JSON, CSV, plots) of a grown style or a strand file; export");
  app->footer(
    "usage: follicle-cli stats (--mesh FILE | --surface NAME) --style STYLE.json [OPTIONS]\n"
    "       follicle-cli stats --strands FILE.vtp|.hair|.obj|.usda|.data [OPTIONS]");
  addSurfaceOptions(*app, a->surface, false);
  app->add_option("--style", a->style, "the style to grow (with --mesh or --surface)");
  app->add_option("--strands",
    a->strands,
    "read strands from a file instead: .vtp, .hair (cyHair), .obj, .usda or .data "
    "(USC-HairSalon)");
  addSeedOption(*app, a->seed);
  app->add_option("--density-mode", a->densityMode, "per_texel|per_area (overrides the style's)")
    ->check(CLI::IsMember({ "per_texel", "per_area" }));
  app
    ->add_option("--max-density",
      a->maxDensity,
      "strands per texel (per_texel) or per unit area (per_area) at density 1 (overrides the "
      "style's)")
    ->check(CLI::PositiveNumber);
  addThreadsOption(*app, a->threads);
  app->add_option("--json", a->json, "write the statistics as JSON (default: to standard output)");
  app->add_option("--csv", a->csv, "write them as CSV rows quantity,statistic,value");
  app->add_option("--strands-csv",
    a->strandsCsv,
    "write one CSV row per strand: id, length, root angle, curvature, root UV, texel, width");
  app
    ->add_option("--plots",
      a->plots,
      "write length.png, root_angle.png (with a surface) and curvature.png histograms into DIR "
      "(made if missing)")
    ->type_name("DIR");
  app->add_option("--density-heatmap",
    a->densityHeatmap,
    "render log2(achieved / requested density) on the surface to a PNG");
  app->add_option("--export",
    a->exportPath,
    "write the strands: .vtp (all arrays), .hair (cyHair), .obj (polylines) or .usda (USD "
    "BasisCurves)");
  addExportOptions(*app, a->exportArguments);
  app->add_option("--bins", a->bins, "histogram bins (default 20)")->check(CLI::Range(1, 10000));
  app->add_flag("--quiet", a->quiet, "no progress on stderr");
  return { app, [a] { return runStats(*a); } };
}
} // namespace follicle::cli
