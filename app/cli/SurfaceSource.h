#pragma once
/**
 * @file SurfaceSource.h
 * @brief The surface hair grows on, from `--mesh FILE` or `--surface NAME`.
 */
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/ParametricSurface.h"
#include "hair/surface/TriangleMesh.h"

#include <memory>
#include <string>

namespace follicle::cli
{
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
  /// The isosurface at @p iso of a volume file (.vti, .mha, .vts), prepared like a mesh file.
  static SurfaceSource fromVolumeFile(const std::string& path,
    float iso,
    const hair::MeshPreparationOptions& options,
    bool quiet);
  /// One of the parametric surfaces by name.
  static SurfaceSource fromParametric(const std::string& name);

  /// A grower for @p style on this surface; both must outlive it.
  hair::HairGrower makeGrower(const hair::Style& style) const;
  std::string description() const { return description_; }

private:
  std::unique_ptr<hair::ParametricSurface> parametric_;
  hair::TriangleMesh mesh_;
  std::string description_;
};
} // namespace follicle::cli
