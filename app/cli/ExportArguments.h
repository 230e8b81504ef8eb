#pragma once
/**
 * @file ExportArguments.h
 * @brief The strand-file options `grow --out` and `stats --export` share: the model's units,
 * the up axis, widths and OBJ segments, over the style's `export` settings.
 */
#include "hair/io/StrandIO.h"
#include "hair/style/Style.h"

#include <optional>
#include <string>

namespace CLI
{
class App;
} // namespace CLI

namespace follicle::cli
{
/// The export options of a command line, as parsed (unset: the style's).
struct ExportArguments
{
  std::optional<std::string> units; ///< unit|m|cm|mm
  std::optional<std::string> up;    ///< y|z
  std::optional<double> width;      ///< root width, object units
  std::optional<double> tipShare;   ///< tip width / root width
  bool objSegments = false;
};

/// Adds `--units`, `--up`, `--width`, `--tip-share` and `--obj-segments`.
void addExportOptions(CLI::App& app, ExportArguments& arguments);

/// The write options: @p arguments over @p style's export settings; the default width from
/// @p modelDiagonal (the surface's, or the strands' when there is none).
hair::StrandWriteOptions resolveExportOptions(const ExportArguments& arguments,
  const hair::ExportParameters& style,
  float modelDiagonal);
} // namespace follicle::cli
