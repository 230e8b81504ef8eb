#pragma once
/**
 * @file Distortion.h
 * @brief How much a mapping distorts the surface: per-face area, stretch and angle distortion,
 * fold-overs, overlaps and texel coverage, with area-weighted summaries.
 *
 * The paper (Baker & King, Section 4.1) names the distortion of cylindrical and spherical
 * mapping as its main limit: where texture space is squeezed, a texel covers more surface and
 * grows sparser hair. These numbers measure that for any surface and mapping.
 *
 * Definitions, per face f with object-space area A_f and texture-space area T_f (signed by the
 * winding of its corners):
 * - area distortion: log2((|T_f| / Σ|T|) / (A_f / ΣA)); 0 where the face gets its share of the
 *   map, +1 where it gets twice its share (denser hair per unit area in per-texel mode).
 * - stretch (Sander, Snyder, Gortler & Hoppe 2001): the singular values Γ ≥ γ of the Jacobian of
 *   texture → surface, with texture space scaled so that Σ|T| = ΣA (the reciprocals of those of
 *   surface → texture). L2 = sqrt((Γ² + γ²) / 2), L∞ = Γ; both 1 for an isometry.
 * - angle distortion: Γ / γ ≥ 1 (1 where the map is conformal).
 * - flipped: T_f has the opposite sign of the total signed texture area (a fold-over).
 * - overlapping: the interior of the face's texture triangle meets another face's, so the same
 *   texel grows hair in two places (modulo 1 in u and/or v when the mapping wraps).
 */
#include "hair/mapping/Mapping.h"
#include "hair/surface/ParametricSurface.h"
#include "hair/surface/TriangleMesh.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hair
{
struct DistortionOptions
{
  bool wrapU = false;           ///< texture space wraps in u: overlaps and coverage modulo 1
  bool wrapV = false;           ///< texture space wraps in v
  int coverageResolution = 256; ///< texel coverage is counted on this many texels squared
  bool detectOverlaps = true;   ///< the texture-space grid search (the costliest part)
  int threads = 0;              ///< for the overlap search; 0 = all cores
};

/// Area-weighted summary of one per-face metric over the faces where it is finite.
struct DistortionSummary
{
  double mean = 0.0; ///< area-weighted mean
  double p95 = 0.0;  ///< area-weighted 95th percentile
  double max = 0.0;
  double min = 0.0;
};

/// Face flags in DistortionReport::flags.
enum DistortionFlag : std::uint8_t
{
  kFaceDegenerate = 1, ///< zero area on the surface or in texture space: metrics are NaN
  kFaceFlipped = 2,
  kFaceOverlapping = 4
};

/**
 * @class DistortionReport
 * @brief Per-face metrics (each shape #F, NaN for degenerate faces) and their summaries.
 */
struct DistortionReport
{
  std::vector<float> areaLog2;
  std::vector<float> stretchL2;
  std::vector<float> stretchLinf;
  std::vector<float> angle;
  std::vector<std::uint8_t> flags; ///< DistortionFlag bits

  DistortionSummary areaLog2Abs; ///< of |areaLog2|
  DistortionSummary stretchL2Summary;
  DistortionSummary stretchLinfSummary;
  DistortionSummary angleSummary;
  /// max / min of the normalised area factor 2^areaLog2 (1 = no area distortion).
  double areaRatioMaxOverMin = 1.0;
  /// Sander's L2 norm of the whole mapping: sqrt(Σ L2² A / Σ A).
  double stretchL2Norm = 1.0;
  double texelCoverage = 0.0; ///< share of the coverageResolution² texels some face covers
  double surfaceArea = 0.0;
  double textureArea = 0.0; ///< Σ|T_f| (unwrapped, so overlaps count twice)
  std::size_t faces = 0;
  std::size_t degenerateFaces = 0;
  std::size_t flippedFaces = 0;
  std::size_t overlappingFaces = 0;
};

/**
 * Distortion of texture coordinates @p tex (one FaceTexCoords per face of @p mesh, as
 * computeFaceTexCoords gives them: seam faces unwrapped beyond u = 1) on @p mesh.
 * Throws hair::Error when tex.size() differs from the number of faces or a coordinate is not
 * finite.
 */
DistortionReport computeDistortion(const TriangleMesh& mesh,
  const std::vector<FaceTexCoords>& tex,
  const DistortionOptions& options = {});

/// Distortion of @p mapping on @p mesh; wrapU is set for cylindrical and spherical mappings.
DistortionReport computeDistortion(const TriangleMesh& mesh,
  const ResolvedMapping& mapping,
  DistortionOptions options = {});

/**
 * The summaries as a JSON object (no per-face arrays), naming @p surface and @p mapping. With
 * @p parametric (the surface measured, tessellated) also "surface_parameters" (its kind and
 * dimensions, parametricSurfaceJson) and "analytic_area_ratio_max_over_min" (its
 * analyticAreaRatio(), null where the area element vanishes): what "area_ratio_max_over_min"
 * should approach under the `parametric` mapping.
 */
std::string distortionToJson(const DistortionReport& report,
  const std::string& surface,
  const std::string& mapping,
  const ParametricSurface* parametric = nullptr);

/// The per-face metrics as CSV: face, area_log2, stretch_l2, stretch_linf, angle, flipped,
/// overlapping (one row per face, NaN written as "nan").
std::string distortionFacesToCsv(const DistortionReport& report);
} // namespace hair
