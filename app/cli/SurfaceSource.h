#pragma once
/**
 * @file SurfaceSource.h
 * @brief The surface hair grows on, from `--mesh FILE`, `--surface NAME` (with its dimensions:
 * `--radius`, `--radii`, `--height`, `--major-radius`, `--minor-radius`) or `--volume FILE
 * --iso VALUE`.
 */
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/ParametricSurface.h"
#include "hair/surface/TriangleMesh.h"

#include <memory>
#include <optional>
#include <string>

namespace CLI
{
class App;
} // namespace CLI

namespace follicle::cli
{
/// The surface options of a command line, as parsed.
struct SurfaceArguments
{
  std::optional<std::string> mesh;
  std::optional<std::string> surface;
  /// --radius, --radii A,B,C, --height, --major-radius, --minor-radius (for --surface)
  hair::ParametricParameters dimensions;
  std::optional<std::string> volume;
  std::optional<double> iso;
  std::optional<std::string> array; ///< the volume's point array (--array NAME)
  double remesh = 0.0;

  /// How many of --mesh, --surface and --volume were given.
  int sourceCount() const;
};

/// Adds `--mesh FILE` and `--surface NAME` with the surface's dimensions (`--radius R`,
/// `--radii A,B,C`, `--height H`, `--major-radius R`, `--minor-radius R`); with @p volumes also
/// `--volume FILE --iso VALUE`, `--array NAME` and `--remesh L`.
void addSurfaceOptions(CLI::App& app, SurfaceArguments& arguments, bool volumes);

/// Only `--surface NAME` and its dimensions (the distortion command's).
void addParametricOptions(CLI::App& app,
  std::optional<std::string>& surface,
  hair::ParametricParameters& dimensions);

/**
 * The parametric surface @p name with @p dimensions (from the command line) over @p style's
 * `surface` dimensions when the style names the same kind (a null @p style: none). A dimension
 * the kind has not is a UsageError naming its option; a bad size a hair::Error.
 */
std::unique_ptr<hair::ParametricSurface> openParametric(const std::string& name,
  const hair::ParametricParameters& dimensions,
  const hair::Style* style);

/**
 * @class SurfaceSource
 * @brief A prepared mesh read from a file, or a parametric surface.
 */
class SurfaceSource
{
public:
  /// Reads and prepares a mesh file (warnings go to stderr unless @p quiet).
  static SurfaceSource fromMeshFile(const std::string& path,
    const hair::MeshPreparationOptions& options,
    bool quiet);
  /// The isosurface at @p iso of a volume file (.vti, .mha, .vts, .vtu, .vtk), its point array
  /// @p array (empty: the scalars), prepared like a mesh file.
  static SurfaceSource fromVolumeFile(const std::string& path,
    float iso,
    const std::string& array,
    const hair::MeshPreparationOptions& options,
    bool quiet);
  /// One of the parametric surfaces by name, with @p dimensions (unset: the defaults).
  static SurfaceSource fromParametric(const std::string& name,
    const hair::ParametricParameters& dimensions = {});
  /**
   * The one surface @p arguments name (a UsageError unless exactly one is given). A parametric
   * surface takes the dimensions of @p style's `surface` when that names the same kind, then
   * those of the command line.
   */
  static SurfaceSource open(const SurfaceArguments& arguments,
    bool quiet,
    const hair::Style* style = nullptr);

  /// A grower for @p style on this surface; both must outlive it.
  hair::HairGrower makeGrower(const hair::Style& style) const;
  std::string description() const { return description_; }
  /// The prepared mesh (the tessellation of a parametric surface).
  const hair::TriangleMesh& mesh() const { return mesh_; }
  /// The parametric surface, or null for a mesh or an isosurface.
  const hair::ParametricSurface* parametric() const { return parametric_.get(); }
  /**
   * The parametric surface's kind and dimensions as a JSON object, as a style's "surface"
   * spells them (`{"kind": "torus", "major_radius": 8, "minor_radius": 3}`), or "null" for a
   * mesh or an isosurface: for reports.
   */
  std::string parametersJson() const;

private:
  std::unique_ptr<hair::ParametricSurface> parametric_;
  hair::TriangleMesh mesh_;
  std::string description_;
};
} // namespace follicle::cli
