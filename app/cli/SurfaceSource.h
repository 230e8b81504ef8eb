#pragma once
/**
 * @file SurfaceSource.h
 * @brief The surface hair grows on, from `--mesh FILE`, `--surface NAME` or `--volume FILE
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
  std::optional<std::string> volume;
  std::optional<double> iso;
  std::optional<std::string> array; ///< the volume's point array (--array NAME)
  double remesh = 0.0;

  /// How many of --mesh, --surface and --volume were given.
  int sourceCount() const;
};

/// Adds `--mesh FILE` and `--surface NAME`; with @p volumes also `--volume FILE --iso VALUE`,
/// `--array NAME` and `--remesh L`.
void addSurfaceOptions(CLI::App& app, SurfaceArguments& arguments, bool volumes);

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
  /// One of the parametric surfaces by name.
  static SurfaceSource fromParametric(const std::string& name);
  /// The one surface @p arguments name (a UsageError unless exactly one is given).
  static SurfaceSource open(const SurfaceArguments& arguments, bool quiet);

  /// A grower for @p style on this surface; both must outlive it.
  hair::HairGrower makeGrower(const hair::Style& style) const;
  std::string description() const { return description_; }

private:
  std::unique_ptr<hair::ParametricSurface> parametric_;
  hair::TriangleMesh mesh_;
  std::string description_;
};
} // namespace follicle::cli
