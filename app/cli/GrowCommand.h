#pragma once
/**
 * @file GrowCommand.h
 * @brief `follicle-cli grow`: a surface and a style in; strands, statistics and a render out.
 */
#include "CommandLine.h"
#include "ExportArguments.h"
#include "RenderArguments.h"
#include "SurfaceSource.h"

#include "hair/growth/GrowthBudget.h"

#include <cstdint>
#include <optional>
#include <string>

namespace follicle::cli
{
/// What `grow` (and `render`, which is grow with only a render out) reads from its command line.
struct GrowArguments
{
  SurfaceArguments surface;
  std::optional<std::string> style;
  std::optional<std::string> mapping; ///< overrides the style's mapping kind
  std::optional<std::uint64_t> seed;
  std::optional<double> time;
  int threads = 0;
  int maxStrands = static_cast<int>(hair::kMaxStrandsPerStyle);
  double maxMemoryGiB =
    static_cast<double>(hair::kDefaultGrowthMemoryLimit) / (1024.0 * 1024.0 * 1024.0);
  /// An animation of the mesh (issue 20): frame files of its topology, grown one by one; --out,
  /// --stats and --render then name numbered files (%04d).
  std::optional<std::string> frames;
  double fps = 24.0; ///< time codes per second of a time-sampled .usda

  std::optional<std::string> out;
  ExportArguments exportArguments; ///< how --out writes
  std::optional<std::string> stats;
  std::optional<std::string> render;
  RenderArguments renderArguments;
  bool quiet = false;
};

/// The options saying what to grow: surface, style, mapping, seed, time, threads, strand and memory
/// caps.
void addGrowInputOptions(CLI::App& app, GrowArguments& arguments);

/// Grows and writes what @p arguments ask for; the exit status.
int runGrow(const GrowArguments& arguments);

/// Registers `grow` with @p cli.
Command addGrowCommand(CLI::App& cli);
} // namespace follicle::cli
