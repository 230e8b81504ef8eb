// Fuzz target: the style-file parser (libhair's JSON reader, then loadStyle on the document).
//
// Oracles beyond "no crash, no sanitizer report": any failure is a hair::Error; a document that
// parses writes back to text that parses to the same document; a style that loads saves and
// loads again to the same parameters (the default colour map is not 8-bit exact, so colours
// are left out).
#include "FuzzSupport.h"

#include "../../libhair/src/io/Json.h"
#include "hair/core/Error.h"
#include "hair/io/ImageIO.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace
{
namespace fs = std::filesystem;

/// The style's folder, holding one small valid map the fuzzer can name ("m.png").
const fs::path& styleFolder()
{
  static const fs::path folder = []
  {
    const fs::path f = follicle::fuzz::scratchFolder() / "style";
    fs::create_directories(f / "sub");
    hair::writeImage(hair::Image(4, 3, 3, 0.5f), f / "m.png", hair::PixelEncoding::UInt8);
    hair::writeImage(hair::Image(2, 2, 3, 0.25f), f / "sub" / "c.png", hair::PixelEncoding::UInt8);
    return f;
  }();
  return folder;
}

bool sameParameters(const hair::Style& a, const hair::Style& b)
{
  const hair::GrowthParameters& g = a.growth;
  const hair::GrowthParameters& h = b.growth;
  return a.name == b.name && g.seed == h.seed && g.densityMode == h.densityMode &&
    g.maxDensity == h.maxDensity && g.maxLength == h.maxLength && g.segments == h.segments &&
    g.stiffness == h.stiffness && g.gravityDirection == h.gravityDirection &&
    g.combScale == h.combScale && a.mapping.kind == b.mapping.kind &&
    a.mapping.axis == b.mapping.axis && a.volume.kind == b.volume.kind &&
    a.volume.volume.radii == b.volume.volume.radii && a.singleStrands == b.singleStrands &&
    a.placement.image == b.placement.image && a.appearance.rootToTip == b.appearance.rootToTip;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hair::json::Value doc;
  try
  {
    doc = hair::json::parse(text);
  }
  catch (const hair::Error&)
  {
    return 0; // invalid JSON: refused, as it should be
  }
  const std::string written = hair::json::write(doc);
  try
  {
    if (!(hair::json::parse(written) == doc))
    {
      follicle::fuzz::violated("json::write does not parse back to the same document");
    }
  }
  catch (const hair::Error&)
  {
    follicle::fuzz::violated("json::write produced text json::parse refuses");
  }
  if (!doc.isObject())
  {
    return 0;
  }

  const fs::path file = styleFolder() / "style.json";
  follicle::fuzz::writeBytes(file, data, size);
  hair::Style style;
  try
  {
    style = hair::loadStyle(file);
  }
  catch (const hair::Error&)
  {
    return 0;
  }
  // A loaded style saves (under fresh file names) and loads back the same.
  const fs::path copy = follicle::fuzz::scratchFolder() / "copy";
  fs::create_directories(copy);
  style.placementFile = "p.png";
  style.colourFile = "c.png";
  style.combFile = "k.png";
  try
  {
    if (style.placement.image.encoding() == hair::PixelEncoding::Float)
    {
      style.placementFile = "p.exr";
    }
    if (style.colour.image.encoding() == hair::PixelEncoding::Float)
    {
      style.colourFile = "c.exr";
    }
    if (style.comb.image.encoding() == hair::PixelEncoding::Float)
    {
      style.combFile = "k.exr";
    }
    hair::saveStyle(style, copy / "style.json");
  }
  catch (const hair::Error&)
  {
    follicle::fuzz::violated("saveStyle refused a style loadStyle accepted");
  }
  try
  {
    if (!sameParameters(style, hair::loadStyle(copy / "style.json")))
    {
      follicle::fuzz::violated("a saved style loads back different");
    }
  }
  catch (const hair::Error&)
  {
    follicle::fuzz::violated("loadStyle refused what saveStyle wrote");
  }
  return 0;
}
