#include "StatsCommand.h"

#include "Arguments.h"
#include "SurfaceSource.h"

#include "hair/analysis/Statistics.h"
#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include "HeatMap.h"
#include "StatisticsPlots.h"
#include "StrandFiles.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>

namespace follicle::cli
{
std::string statsUsage()
{
  return R"(usage: follicle-cli stats (--mesh FILE | --surface NAME) --style STYLE.json [options]
       follicle-cli stats --strands FILE.vtp|FILE.hair [options]
  --seed N              random seed (overrides the style's)
  --density-mode M      per_texel|per_area (overrides the style's)
  --max-density D       strands per texel (per_texel) or per unit area (per_area) at
                        density 1 (overrides the style's)
  --threads N           threads (0 = all cores, the default)
  --json FILE.json      write the statistics as JSON (default: to standard output)
  --csv FILE.csv        write them as CSV rows quantity,statistic,value
  --plots DIR           write length.png, root_angle.png and curvature.png histograms into DIR
  --density-heatmap F   render log2(achieved / requested density) on the surface to F.png
  --export FILE         write the strands: .vtp (all arrays), .hair (cyHair), .obj
                        (polylines) or .usda (USD BasisCurves)
  --width W             strand width for .hair and .usda (default 0.01)
  --bins N              histogram bins (default 20)
  --quiet               no progress on stderr
)";
}

int runStats(const std::vector<std::string>& args)
{
  const Arguments a(args,
    { "--mesh",
      "--surface",
      "--style",
      "--strands",
      "--seed",
      "--density-mode",
      "--threads",
      "--json",
      "--csv",
      "--plots",
      "--density-heatmap",
      "--export",
      "--width",
      "--bins" },
    { "--quiet" });
  const bool quiet = a.has("--quiet");
  const int threads = a.integer("--threads", 0, 0, 1024);
  const int bins = a.integer("--bins", 20, 1, 10000);
  const double width = a.number("--width", 0.01);
  if (!(width > 0.0))
  {
    throw UsageError{ "--width must be positive" };
  }
  const int sources =
    (a.has("--mesh") ? 1 : 0) + (a.has("--surface") ? 1 : 0) + (a.has("--strands") ? 1 : 0);
  if (sources != 1)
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

  hair::GroomStatistics statistics;
  hair::Groom groom;
  if (const auto strands = a.value("--strands"))
  {
    if (a.has("--style") || a.has("--density-heatmap"))
    {
      throw UsageError{
        "--style and --density-heatmap need a surface (--mesh or --surface), not --strands"
      };
    }
    groom = readStrandFile(*strands);
    statistics = hair::computeStrandStatistics(groom, bins);
    progress("read " + std::to_string(groom.strandCount()) + " strands from " + *strands);
  }
  else
  {
    hair::Style style = hair::loadStyle(a.required("--style"));
    if (a.has("--seed"))
    {
      style.growth.seed = static_cast<std::uint64_t>(a.integer("--seed", 1, 0, 2147483647));
    }
    if (const auto mode = a.value("--density-mode"))
    {
      if (*mode != "per_texel" && *mode != "per_area")
      {
        throw UsageError{ "--density-mode expects per_texel|per_area, got '" + *mode + "'" };
      }
      style.growth.densityMode =
        *mode == "per_area" ? hair::DensityMode::PerArea : hair::DensityMode::PerTexel;
    }
    if (a.has("--max-density"))
    {
      const double d = a.number("--max-density", 1.0);
      if (!(d > 0.0) || !std::isfinite(d))
      {
        throw UsageError{ "--max-density must be positive" };
      }
      style.growth.maxDensity = static_cast<float>(d);
    }
    const SurfaceSource surface = a.has("--mesh")
      ? SurfaceSource::fromMeshFile(*a.value("--mesh"), {}, quiet)
      : SurfaceSource::fromParametric(*a.value("--surface"));
    const hair::HairGrower grower = surface.makeGrower(style);
    const auto start = std::chrono::steady_clock::now();
    groom = grower.grow(threads);
    const double growMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    hair::StatisticsOptions options;
    options.bins = bins;
    options.threads = threads;
    options.faceDensity = a.has("--density-heatmap");
    statistics = hair::computeStatistics(groom, grower, options);
    statistics.growMilliseconds = growMs;
    progress("grew " + std::to_string(groom.strandCount()) + " strands on " +
      surface.description() + "; density RMSE " + std::to_string(statistics.density.rmseRelative));
    if (const auto path = a.value("--density-heatmap"))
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

  const std::string json = hair::statisticsToJson(statistics);
  if (const auto path = a.value("--json"))
  {
    hair::writeFileAtomically(*path, json);
  }
  else if (!a.has("--csv"))
  {
    std::cout << json;
  }
  if (const auto path = a.value("--csv"))
  {
    hair::writeFileAtomically(*path, hair::statisticsToCsv(statistics));
  }
  if (const auto folder = a.value("--plots"))
  {
    for (const std::string& written : writeStatisticsPlots(statistics, *folder))
    {
      progress("wrote " + written);
    }
  }
  if (const auto path = a.value("--export"))
  {
    writeStrandFile(groom, *path, static_cast<float>(width));
    progress("wrote strands to " + *path);
  }
  return 0;
}
} // namespace follicle::cli
