#pragma once
/**
 * @file StrandIO.h
 * @brief Strands in interchange formats, written and read back: Cem Yuksel's cyHair `.hair`,
 * OBJ polylines, USD ASCII `.usda` BasisCurves, and (read only) the USC-HairSalon `.data` of
 * published hair models. VTK `.vtp` lives in vtkHairWidgets (StrandFiles.h), which also picks the
 * format by extension. Alembic is not packaged in Debian 12 and is not offered.
 *
 * Every writer replaces its file atomically (hair/AtomicFile.h). Strands are written in the
 * groom's order: tile by tile, the single strands last. A model's units are a claim written
 * into the file (USD `metersPerUnit`, the cyHair info text, an OBJ comment), never a rescaling;
 * the up axis Z turns the points +90° about X.
 */
#include "hair/growth/Groom.h"
#include "hair/style/Style.h"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hair
{
/// Default root width: this share of the model's bounding-box diagonal (about 70 µm on a head).
inline constexpr float kDefaultWidthFraction = 2.0e-4f;

/// How strands are written.
struct StrandWriteOptions
{
  float rootWidth = 0.01f; ///< object units
  float tipWidth = 0.01f;  ///< linear from root to tip
  LengthUnit units = LengthUnit::Unit;
  UpAxis up = UpAxis::Y;
  bool objSegments = false; ///< OBJ: one 2-index `l` line per segment instead of one per strand
  /// More than 1: strands as smooth curves through their nodes (growth/SmoothStrands), this many
  /// points a segment in polyline files; USD writes cubic Catmull-Rom curves through the nodes.
  int curveSamples = 1;
};

/// The options a style's export settings give for a model whose bounding-box diagonal is
/// @p modelDiagonal (the default width is kDefaultWidthFraction of it).
StrandWriteOptions strandWriteOptions(const ExportParameters& parameters, float modelDiagonal);

/**
 * The strands a polyline file holds: @p groom itself, or, with StrandWriteOptions::curveSamples
 * above 1, its smooth curves sampled (growth/SmoothStrands), kept in @p smoothed.
 */
const Groom& polylinesToWrite(const Groom& groom,
  const StrandWriteOptions& options,
  std::optional<Groom>& smoothed);

/// The width of node @p node of @p nodes of a strand @p root wide at its root and @p tip at its
/// tip: linear from root to tip along the nodes (the nodes of a grown strand are evenly spaced,
/// so also along its arc length). What strandNodeWidths() and VTK's line renderer give a node.
float taperedNodeWidth(float root, float tip, std::size_t node, std::size_t nodes);

/**
 * Every node's width, strand by strand in groom order (#strands × nodes per strand): a strand's
 * own root width and tip share where its tile has them (a thickness map), else the options',
 * linear from root to tip. What every strand writer writes.
 */
std::vector<float> strandNodeWidths(const Groom& groom, const StrandWriteOptions& options);

/// The diagonal of the box around every node of @p groom (0 when it is empty).
float groomDiagonal(const Groom& groom);
/// The diagonal of the box around @p points (0 when empty): a model's size, from its vertices.
float pointsDiagonal(std::span<const glm::vec3> points);

/// "unit", "m", "cm", "mm".
const char* lengthUnitName(LengthUnit units);
/// The unit named so, or nullopt.
std::optional<LengthUnit> parseLengthUnit(const std::string& name);
/// Metres per unit of @p units; nullopt for LengthUnit::Unit (no claim).
std::optional<double> metresPerUnit(LengthUnit units);

/// A point as written with up axis @p up: (x, y, z), or (x, −z, y) for Z up.
glm::vec3 toExportFrame(const glm::vec3& p, UpAxis up);

/// Strands read from a file, and what the file said about them.
struct StrandData
{
  Groom groom; ///< one tile; every strand has the same node count (see resampledStrands)
  /// Width per node (#strands × nodes per strand), empty when the file has none.
  std::vector<float> widths;
  bool hasColours = false;         ///< false: the groom's colours are the format's default
  bool hasRootUvs = false;         ///< true: the groom's tile has rootUvs
  std::optional<LengthUnit> units; ///< what the file claims, when it does
  std::optional<UpAxis> up;
  /// Strands of other node counts than the most, resampled by arc length to it.
  std::size_t resampledStrands = 0;
  std::size_t droppedStrands = 0; ///< strands of fewer than two points, left out
};

/**
 * @brief Polylines of any point counts as a StrandData: strands of fewer than two points are
 * dropped, the rest resampled by arc length to the largest point count when counts differ
 * (exact copies when they agree). Lengths are measured along the polylines.
 * @param counts points per strand; shape #strands.
 * @param points every strand's points, root first; shape sum(counts).
 * @param colours per strand (#strands) or empty (grey).
 * @param widths per point (sum(counts)) or empty.
 * Throws hair::Error naming @p file when no strand is left or a point is not finite.
 */
StrandData importPolylines(const std::string& file,
  const std::vector<std::size_t>& counts,
  const std::vector<glm::vec3>& points,
  std::vector<glm::vec3> colours,
  const std::vector<float>& widths);

/**
 * @brief Writes cyHair per Cem Yuksel's reference `cyHairFile.h`: the 128-byte header ("HAIR",
 * strand and point counts, array flags segments | points | thickness | colour, default
 * segments, thickness = the root width, transparency 0 (opaque), colour = the mean strand
 * colour, info text with the units and up axis), then the segments (uint16 per strand), points
 * (float xyz), thickness (float per point) and colour (float rgb per point) arrays,
 * little-endian. Throws hair::Error naming the file when it cannot be written, or when a strand
 * has more than 65,535 segments.
 */
void writeCyHair(const Groom& groom,
  const std::filesystem::path& file,
  const StrandWriteOptions& options = {});

/**
 * @brief Reads a cyHair file: strands of other segment counts are resampled (importPolylines),
 * thickness and colour arrays or the header's defaults.
 *
 * Throws hair::Error "<file>: <problem>" for a bad signature, counts that disagree with each
 * other or with the file size (checked before allocating), or non-finite points.
 */
StrandData readCyHair(const std::filesystem::path& file);

/// Writes OBJ polylines: `v x y z` per node, then `l i j …` (1-based) per strand, or one
/// `l i j` per segment with StrandWriteOptions::objSegments; a comment header gives the counts,
/// units and up axis.
void writeObjPolylines(const Groom& groom,
  const std::filesystem::path& file,
  const StrandWriteOptions& options = {});

/// Reads the `v` and `l` lines of an OBJ file as strands: an `l` line that starts where the
/// previous one ended continues its strand (2-index segments join up again). Throws hair::Error
/// naming the file and line for bad numbers or indices, or when it holds no line elements.
StrandData readObjPolylines(const std::filesystem::path& file);

/**
 * @brief Writes a USD ASCII layer with one `BasisCurves` prim "Hair": `upAxis`, `metersPerUnit`
 * (only when the units are known), type "linear", `extent`, curveVertexCounts, points, widths
 * (varying: one per node, root to tip), `primvars:displayColor` (uniform: one per strand,
 * linear Rec.709 as USD expects, from the groom's display sRGB) and `primvars:st` (uniform: the
 * root's texture coordinates, NaN for single strands), when the groom has root UVs.
 */
void writeUsda(const Groom& groom,
  const std::filesystem::path& file,
  const StrandWriteOptions& options = {});

/**
 * @class UsdaAnimationWriter
 * @brief One USD ASCII layer for an animation: writeUsda's prim, its points and extent
 * time-sampled (frame k at time code k; startTimeCode, endTimeCode and timeCodesPerSecond in the
 * layer's metadata), the counts, widths, colours and coordinates from the first frame (every
 * frame must have its strands and nodes). Frames stream to a temporary sibling, renamed over the
 * target by finish(): a failure or an unfinished animation leaves the target as it was.
 */
class UsdaAnimationWriter
{
public:
  UsdaAnimationWriter(std::filesystem::path file,
    int frames,
    double framesPerSecond,
    StrandWriteOptions options = {});
  ~UsdaAnimationWriter();
  UsdaAnimationWriter(const UsdaAnimationWriter&) = delete;
  UsdaAnimationWriter& operator=(const UsdaAnimationWriter&) = delete;

  /// Appends the next frame; throws hair::Error for one frame too many or other curves.
  void addFrame(const Groom& groom);
  /// Closes the layer and renames it over the target; throws unless every frame was added.
  void finish();

private:
  std::filesystem::path file_;
  std::filesystem::path temporary_;
  std::ofstream stream_;
  int frames_ = 0;
  int written_ = 0;
  std::size_t strands_ = 0;
  int nodes_ = 0;
  float pad_ = 0.0f; ///< half the widest strand: the extent past the nodes
  std::vector<std::string> extents_;
  StrandWriteOptions options_;
};

/// Reads the first BasisCurves prim of a `.usda` layer written as writeUsda writes it
/// (curveVertexCounts, points, widths, primvars:displayColor, primvars:st; upAxis,
/// metersPerUnit). Throws hair::Error naming the file for a missing array or counts that
/// disagree.
StrandData readUsda(const std::filesystem::path& file);

/// Reads the USC-HairSalon `.data` format (Hu et al.): int32 strand count, then per strand an
/// int32 point count and that many float xyz, little-endian. Sizes are checked against the file
/// before allocating; strands of one point (the format's "no hair here") are dropped.
StrandData readHairSalonData(const std::filesystem::path& file);

/// Builds a groom of one tile from flat node data: @p nodes (#strands × nodesPerStrand),
/// @p colours (#strands). Lengths are measured along the polylines; texels are
/// Groom::kSingleStrandTexel (none known: a file's strands sit at points, not on a map).
Groom makeImportedGroom(int nodesPerStrand,
  std::vector<glm::vec3> nodes,
  std::vector<glm::vec3> colours);
} // namespace hair
