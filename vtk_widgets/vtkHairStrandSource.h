#pragma once
/**
 * @class vtkHairStrandSource
 * @brief Turns a hair::Groom into polylines, one cell per strand.
 *
 * The output holds every strand of every tile, in tile order (map tiles first, then the
 * single-strand tile), root first, or of the tiles chosen with SetTiles(), every
 * StrandStride-th strand of each. Arrays:
 * - point data "Colour": unsigned char RGB, the strand's display colour (colour maps hold
 *   colours as painted, sRGB), so a mapper in direct-scalars mode shows it as the user picked it;
 * - point data "Tangent": float unit tangent (central differences, one-sided at the ends); a
 *   Kajiya-Kay shader reads it as a vertex attribute;
 * - point data "StrandParameter": float, normalised arc length, 0 at the root and 1 at the tip;
 * - point data "Width", only when a converted tile carries widths (a thickness map,
 *   hair::StrandTile::widths): float, the node's width in object units, the strand's root
 *   width at the root to root width × tip share at the tip, linear along the nodes
 *   (hair::taperedNodeWidth: what the exports and the path tracer give it); 0 for the strands of
 *   tiles without widths (single strands);
 * - cell data "StrandId": vtkIdType, the strand's index in this output;
 * - with StrandAttributes on, also what a strand file keeps of each strand (vtkHairStrandWriter):
 *   cell data "Length" (float), "Texel" (unsigned int; 4294967295 for single strands),
 *   "StrandColour" (float RGB, the exact colour) and "RootUV" (float pair, the root's texture
 *   coordinates; NaN for single strands and strands read without them).
 * The names are the constants of follicle::strand_arrays, below.
 *
 * The source keeps a pointer, not a copy: the groom must outlive the source's updates. The
 * source cannot see edits to the groom, so call GroomChanged() after regrowing (or Modified()).
 *
 * Cells are built with vtkCellArray::SetData(offsets, connectivity) rather than cell by cell,
 * in parallel over strands, with 32-bit ids while the point count allows. Large arrays are
 * allocated 2 MiB aligned and advised as transparent huge pages: a first build of 100k strands
 * writes ~60 MB of fresh memory, and 4 KiB page faults were most of its time. The source keeps the
 * arrays of its last output and, on the next update, rewrites in place those that nobody else
 * references any more (and keeps the cells if the strand and node counts are unchanged); arrays
 * still referenced elsewhere, e.g. by a shallow copy, are replaced by fresh ones, so kept copies
 * never change.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkPolyDataAlgorithm.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace hair
{
class Groom;
}

/// The names of vtkHairStrandSource's arrays, which are also those of Follicle's `.vtp` strand
/// files: use these, never the bare strings.
namespace follicle::strand_arrays
{
inline constexpr const char* kColour = "Colour";                   ///< point data, uchar RGB
inline constexpr const char* kTangent = "Tangent";                 ///< point data, float xyz
inline constexpr const char* kStrandParameter = "StrandParameter"; ///< point data, float
inline constexpr const char* kStrandId = "StrandId";               ///< cell data, vtkIdType
inline constexpr const char* kLength = "Length";                   ///< cell data, float
inline constexpr const char* kTexel = "Texel";                     ///< cell data, uint
inline constexpr const char* kStrandColour = "StrandColour";       ///< cell data, float RGB
inline constexpr const char* kRootUv = "RootUV";                   ///< cell data, float uv
inline constexpr const char* kWidth = "Width";   ///< point data, float (thickness map)
inline constexpr const char* kUnits = "Units";   ///< field data, string (strand files only)
inline constexpr const char* kUpAxis = "UpAxis"; ///< field data, string (strand files only)
} // namespace follicle::strand_arrays

class VTKHAIRWIDGETS_EXPORT vtkHairStrandSource : public vtkPolyDataAlgorithm
{
public:
  static vtkHairStrandSource* New();
  // No semicolon: the macro ends in a member definition and -Wpedantic rejects an extra one.
  // clang-format off
  vtkTypeMacro(vtkHairStrandSource, vtkPolyDataAlgorithm)
    // clang-format on
    void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The groom to convert, or nullptr for an empty output. Not owned.
  void SetGroom(const hair::Groom* groom);
  const hair::Groom* GetGroom() const { return this->Groom; }

  /// Tells the pipeline that the groom's strands changed in place.
  void GroomChanged() { this->Modified(); }

  /// Converts only these tiles (indices into the groom's tiles, in this order); tiles past the
  /// groom's end are skipped. An interactive view splits a groom into chunks of tiles, so that
  /// a brush stamp rebuilds and re-uploads only the chunks it touched.
  void SetTiles(std::vector<std::size_t> tiles);
  /// Converts every tile (the default).
  void SetAllTiles();
  bool GetConvertsAllTiles() const { return !this->Tiles.has_value(); }

  ///@{
  /// Keeps every n-th strand of each tile (1, the default, keeps all): a lighter preview of
  /// the same groom to draw while the user paints.
  vtkSetClampMacro(StrandStride, int, 1, 1 << 20);
  vtkGetMacro(StrandStride, int);
  ///@}

  ///@{
  /// Also gives each strand's Length, Texel and StrandColour as cell data (off by default: a
  /// view does not need them): what vtkHairStrandWriter's files keep.
  vtkSetMacro(StrandAttributes, bool);
  vtkGetMacro(StrandAttributes, bool);
  vtkBooleanMacro(StrandAttributes, bool);
  ///@}

protected:
  vtkHairStrandSource();
  ~vtkHairStrandSource() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkHairStrandSource(const vtkHairStrandSource&) = delete;
  void operator=(const vtkHairStrandSource&) = delete;

  const hair::Groom* Groom = nullptr;
  std::optional<std::vector<std::size_t>> Tiles;
  int StrandStride = 1;
  bool StrandAttributes = false;
  struct BufferCache;
  std::unique_ptr<BufferCache> Buffers;
};
