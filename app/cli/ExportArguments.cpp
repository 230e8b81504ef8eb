#include "ExportArguments.h"

#include <CLI/CLI.hpp>

namespace follicle::cli
{
void addExportOptions(CLI::App& app, ExportArguments& arguments)
{
  ExportArguments* a = &arguments;
  app
    .add_option("--units",
      a->units,
      "the model's length unit, written into strand files (USD metersPerUnit): unit (no claim, "
      "the default), m, cm or mm; never rescales")
    ->check(CLI::IsMember({ "unit", "m", "cm", "mm" }));
  app
    .add_option("--up",
      a->up,
      "up axis of strand files: y (Follicle's, the default) or z (points turned +90 degrees "
      "about X)")
    ->check(CLI::IsMember({ "y", "z" }));
  app
    .add_option("--width",
      a->width,
      "strand root width in object units (default: the style's export.width, else 1/5000 of "
      "the model's bounding-box diagonal)")
    ->check(CLI::PositiveNumber);
  app
    .add_option(
      "--tip-share", a->tipShare, "tip width as a share of the root width, 0..1 (default 1)")
    ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--obj-segments",
    a->objSegments,
    ".obj: one 2-index line per segment (for importers that keep only a polyline's first "
    "segment)");
}

hair::StrandWriteOptions resolveExportOptions(const ExportArguments& a,
  const hair::ExportParameters& style,
  float modelDiagonal)
{
  hair::ExportParameters p = style;
  if (a.units)
  {
    p.units = hair::parseLengthUnit(*a.units).value_or(p.units);
  }
  if (a.up)
  {
    p.up = *a.up == "z" ? hair::UpAxis::Z : hair::UpAxis::Y;
  }
  if (a.width)
  {
    p.width = static_cast<float>(*a.width);
  }
  if (a.tipShare)
  {
    p.tipShare = static_cast<float>(*a.tipShare);
  }
  hair::StrandWriteOptions options = hair::strandWriteOptions(p, modelDiagonal);
  options.objSegments = a.objSegments;
  return options;
}
} // namespace follicle::cli
