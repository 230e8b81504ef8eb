#include "GrowCommand.h"

#include "Arguments.h"
#include "SurfaceSource.h"

#include "hair/analysis/Statistics.h"
#include "hair/core/Error.h"
#include "hair/growth/GrowthBudget.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include "GroomRendering.h"
#include "SurfaceTexture.h"
#include "vtkHairStrandSource.h"

#include <vtkNew.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace follicle::cli
{
std::string growUsage()
{
  return R"(usage: follicle-cli grow (--mesh FILE | --surface sphere|ellipsoid|cylinder|torus
                         | --volume FILE --iso VALUE) --style STYLE.json [options]
  --volume FILE       grow on the isosurface of a volume (.vti, .mha/.mhd, .vts) ...
  --iso VALUE         ... at this value (values at or above it are inside)
  --seed N            random seed (overrides the style's)
  --time T            growth time (length += growth rate x time)
  --threads N         threads for growth (0 = all cores, the default)
  --remesh L          isotropic remeshing of the mesh to edge length L first
  --max-strands N     cap on map strands (default and most 10000000): denser maps are thinned
  --max-memory GIB    refuse up front a growth estimated above GIB GiB (default 24, and never
                      more than the machine has)
  --out FILE.vtp      write the strands as VTK polylines
  --stats FILE.json   write strand statistics
  --render FILE.png   render the groom on the surface
  --size WxH          render size (default 800x800)
  --view V            front|back|left|right|top (default front)
  --zoom Z            camera zoom (default 1)
  --line-width W      strand width in pixels (default 1)
  --world-width W     strand width in world units instead (thinner as the camera moves away)
  --shading S         flat|kajiya-kay (default: the style's appearance, else flat)
  --root-to-tip F     0..1: darker roots, lighter tips (default: the style's, else 0)
  --light-azimuth A   Kajiya-Kay key light, degrees right of the camera (default 40)
  --light-elevation E Kajiya-Kay key light, degrees above the camera (default 35)
  --background R,G,B  background colour, each in [0, 1] (default 0.1,0.1,0.12)
  --show-volume       draw the style's bounding volume as a translucent wireframe
  --texture-surface   paint the colour map on the surface (a preview: seams may smear)
  --quiet             no progress on stderr
)";
}

namespace
{
void parseSize(const std::string& text, RenderOptions& options)
{
  const auto x = text.find('x');
  try
  {
    if (x == std::string::npos)
    {
      throw std::invalid_argument(text);
    }
    std::size_t used = 0;
    options.width = std::stoi(text.substr(0, x), &used);
    options.height = std::stoi(text.substr(x + 1));
  }
  catch (const std::exception&)
  {
    throw UsageError{ "--size expects WxH, got '" + text + "'" };
  }
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
  {
    throw UsageError{ "--size must be between 16x16 and 8192x8192, got '" + text + "'" };
  }
}

void writeStrands(const hair::Groom& groom, const std::string& path)
{
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  vtkNew<vtkXMLPolyDataWriter> writer;
  const std::filesystem::path temporary = hair::temporarySiblingPath(path);
  writer->SetFileName(temporary.string().c_str());
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetDataModeToBinary();
  if (writer->Write() == 0)
  {
    std::filesystem::remove(temporary);
    throw hair::Error(path + ": cannot write the strands");
  }
  hair::replaceWithTemporary(temporary, path);
}

std::array<double, 3> parseBackground(const std::string& text)
{
  std::array<double, 3> rgb{};
  std::istringstream in(text);
  char comma1 = 0;
  char comma2 = 0;
  in >> rgb[0] >> comma1 >> rgb[1] >> comma2 >> rgb[2];
  const bool ok = in && comma1 == ',' && comma2 == ',' && (in >> std::ws).eof() &&
    std::all_of(rgb.begin(), rgb.end(), [](double c) { return c >= 0.0 && c <= 1.0; });
  if (!ok)
  {
    throw UsageError{ "--background expects R,G,B with each in [0, 1], got '" + text + "'" };
  }
  return rgb;
}

/// The render options of the command line; checked here so that a bad one fails before growth.
/// Render options from the command line; the style's appearance gives the defaults.
RenderOptions parseRenderOptions(const Arguments& a, const hair::AppearanceParameters& appearance)
{
  RenderOptions renderOptions;
  if (const auto size = a.value("--size"))
  {
    parseSize(*size, renderOptions);
  }
  renderOptions.view = a.value("--view").value_or("front");
  if (renderOptions.view != "front" && renderOptions.view != "back" &&
    renderOptions.view != "left" && renderOptions.view != "right" && renderOptions.view != "top")
  {
    throw UsageError{ "--view expects front|back|left|right|top, got '" + renderOptions.view +
      "'" };
  }
  renderOptions.zoom = a.number("--zoom", 1.0);
  renderOptions.lineWidth = a.number("--line-width", 1.0);
  if (renderOptions.zoom <= 0.0 || renderOptions.lineWidth <= 0.0)
  {
    throw UsageError{ "--zoom and --line-width must be positive" };
  }
  renderOptions.worldWidth = a.number("--world-width", 0.0);
  if (a.has("--world-width") && !(renderOptions.worldWidth > 0.0))
  {
    throw UsageError{ "--world-width must be positive" };
  }
  renderOptions.shading = appearance.kajiyaKay ? StrandShading::KajiyaKay : StrandShading::Flat;
  if (const auto shading = a.value("--shading"))
  {
    const auto parsed = parseStrandShading(*shading);
    if (!parsed)
    {
      throw UsageError{ "--shading expects flat|kajiya-kay, got '" + *shading + "'" };
    }
    renderOptions.shading = *parsed;
  }
  renderOptions.rootToTip = a.number("--root-to-tip", appearance.rootToTip);
  if (!(renderOptions.rootToTip >= 0.0 && renderOptions.rootToTip <= 1.0))
  {
    throw UsageError{ "--root-to-tip must be in [0, 1]" };
  }
  renderOptions.lightAzimuth = a.number("--light-azimuth", renderOptions.lightAzimuth);
  renderOptions.lightElevation = a.number("--light-elevation", renderOptions.lightElevation);
  if (!std::isfinite(renderOptions.lightAzimuth) ||
    !(std::abs(renderOptions.lightElevation) <= 90.0))
  {
    throw UsageError{ "--light-azimuth must be finite, --light-elevation in [-90, 90] degrees" };
  }
  if (const auto background = a.value("--background"))
  {
    renderOptions.background = parseBackground(*background);
  }
  renderOptions.showVolume = a.has("--show-volume");
  renderOptions.textureSurface = a.has("--texture-surface");
  return renderOptions;
}

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}
} // namespace

int runGrow(const std::vector<std::string>& args)
{
  const Arguments a(args,
    { "--mesh",
      "--surface",
      "--volume",
      "--iso",
      "--style",
      "--seed",
      "--time",
      "--threads",
      "--remesh",
      "--out",
      "--max-strands",
      "--max-memory",
      "--stats",
      "--render",
      "--size",
      "--view",
      "--zoom",
      "--line-width",
      "--world-width",
      "--shading",
      "--root-to-tip",
      "--light-azimuth",
      "--light-elevation",
      "--background" },
    { "--quiet", "--show-volume", "--texture-surface" });
  const bool quiet = a.has("--quiet");
  const int sources =
    (a.has("--mesh") ? 1 : 0) + (a.has("--surface") ? 1 : 0) + (a.has("--volume") ? 1 : 0);
  if (sources != 1)
  {
    throw UsageError{ "give exactly one of --mesh FILE, --surface NAME and --volume FILE" };
  }
  if (a.has("--volume") != a.has("--iso"))
  {
    throw UsageError{ "--volume FILE and --iso VALUE go together" };
  }
  const int threads = a.integer("--threads", 0, 0, 1024);
  const double maxStrands = a.integer("--max-strands",
    static_cast<int>(hair::kMaxStrandsPerStyle),
    0,
    static_cast<int>(hair::kMaxStrandsPerStyle));
  const double maxMemoryGiB = a.number("--max-memory",
    static_cast<double>(hair::kDefaultGrowthMemoryLimit) / (1024.0 * 1024.0 * 1024.0));
  if (!(maxMemoryGiB > 0.0) || maxMemoryGiB > 1e6)
  {
    throw UsageError{ "--max-memory expects a positive number of GiB" };
  }

  const auto progress = [quiet](const std::string& line)
  {
    if (!quiet)
    {
      std::cerr << "follicle-cli: " << line << '\n';
    }
  };

  const std::string stylePath = a.required("--style");
  hair::Style style = hair::loadStyle(stylePath);
  if (a.has("--seed"))
  {
    style.growth.seed = static_cast<std::uint64_t>(a.integer("--seed", 1, 0, 2147483647));
  }
  style.growth.time = static_cast<float>(a.number("--time", style.growth.time));
  const RenderOptions renderOptions = parseRenderOptions(a, style.appearance);

  const auto loadStart = std::chrono::steady_clock::now();
  hair::MeshPreparationOptions preparation;
  preparation.remeshEdgeLength = a.number("--remesh", 0.0);
  const SurfaceSource surface = a.has("--mesh")
    ? SurfaceSource::fromMeshFile(*a.value("--mesh"), preparation, quiet)
    : a.has("--volume")
    ? SurfaceSource::fromVolumeFile(
        *a.value("--volume"), static_cast<float>(a.number("--iso", 0.0)), preparation, quiet)
    : SurfaceSource::fromParametric(*a.value("--surface"));
  const hair::HairGrower grower = surface.makeGrower(style);
  progress("prepared " + surface.description() + " in " +
    std::to_string(static_cast<int>(millisecondsSince(loadStart))) + " ms");

  // The strand cap and the memory estimate, before anything is grown (doc/LIMITS.md).
  const hair::GrowthBudgetResult budget = hair::checkGrowthBudget(grower,
    style,
    stylePath,
    a.has("--out"),
    a.has("--render"),
    static_cast<std::uint64_t>(maxMemoryGiB * 1024.0 * 1024.0 * 1024.0),
    maxStrands);
  if (budget.capped)
  {
    std::cerr << "follicle-cli: warning: " << budget.warning << '\n';
  }

  const auto growStart = std::chrono::steady_clock::now();
  const hair::Groom groom = grower.grow(threads);
  const double growMs = millisecondsSince(growStart);
  std::ostringstream grown;
  grown << "grew " << groom.strandCount() << " strands (" << groom.nodeCount() << " nodes) in "
        << growMs << " ms";
  progress(grown.str());

  if (const auto stats = a.value("--stats"))
  {
    hair::GroomStatistics statistics = hair::computeStatistics(groom, grower);
    statistics.growMilliseconds = growMs;
    hair::writeFileAtomically(*stats, hair::statisticsToJson(statistics));
    progress("wrote statistics to " + *stats);
  }
  if (const auto out = a.value("--out"))
  {
    writeStrands(groom, *out);
    progress("wrote strands to " + *out);
  }
  if (const auto render = a.value("--render"))
  {
    const auto renderStart = std::chrono::steady_clock::now();
    RenderExtras extras;
    extras.volume = grower.volume();
    if (renderOptions.showVolume && !extras.volume)
    {
      progress("the style has no bounding volume: --show-volume draws nothing");
    }
    if (renderOptions.textureSurface)
    {
      extras.surfaceTexture = &grower.style().colour.image;
      extras.surfaceUVs = surfaceTextureCoordinates(grower.displayMesh(), grower.mapping());
      if (extras.surfaceUVs.empty())
      {
        progress("the surface has no texture coordinates: --texture-surface draws skin");
        extras.surfaceTexture = nullptr;
      }
    }
    renderToPng(grower.displayMesh(), groom, renderOptions, *render, extras);
    progress("rendered " + *render + " in " +
      std::to_string(static_cast<int>(millisecondsSince(renderStart))) + " ms");
  }
  return 0;
}
} // namespace follicle::cli
