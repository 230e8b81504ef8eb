#include "GrowCommand.h"

#include "Arguments.h"
#include "SurfaceSource.h"

#include "hair/AtomicFile.h"
#include "hair/Error.h"
#include "hair/Statistics.h"
#include "hair/Style.h"

#include "vtkHairRenderer.h"
#include "vtkHairStrandSource.h"

#include <vtkNew.h>
#include <vtkXMLPolyDataWriter.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace follicle::cli
{
std::string growUsage()
{
  return R"(usage: follicle-cli grow (--mesh FILE | --surface sphere|ellipsoid|cylinder|torus)
                        --style STYLE.json [options]
  --seed N            random seed (overrides the style's)
  --time T            growth time (length += growth rate x time)
  --threads N         threads for growth (0 = all cores, the default)
  --remesh L          isotropic remeshing of the mesh to edge length L first
  --out FILE.vtp      write the strands as VTK polylines
  --stats FILE.json   write strand statistics
  --render FILE.png   render the groom on the surface
  --size WxH          render size (default 800x800)
  --view V            front|back|left|right|top (default front)
  --zoom Z            camera zoom (default 1)
  --line-width W      strand width in pixels (default 1)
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

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

int runGrow(const std::vector<std::string>& args)
{
  const Arguments a(args,
    { "--mesh", "--surface", "--style", "--seed", "--time", "--threads", "--remesh", "--out",
      "--stats", "--render", "--size", "--view", "--zoom", "--line-width" },
    { "--quiet" });
  const bool quiet = a.has("--quiet");
  if (a.has("--mesh") == a.has("--surface"))
  {
    throw UsageError{ "give exactly one of --mesh FILE and --surface NAME" };
  }
  const int threads = a.integer("--threads", 0, 0, 1024);
  RenderOptions renderOptions;
  if (const auto size = a.value("--size"))
  {
    parseSize(*size, renderOptions);
  }
  renderOptions.view = a.value("--view").value_or("front");
  if (renderOptions.view != "front" && renderOptions.view != "back" && renderOptions.view != "left" &&
    renderOptions.view != "right" && renderOptions.view != "top")
  {
    throw UsageError{ "--view expects front|back|left|right|top, got '" + renderOptions.view + "'" };
  }
  renderOptions.zoom = a.number("--zoom", 1.0);
  renderOptions.lineWidth = a.number("--line-width", 1.0);
  if (renderOptions.zoom <= 0.0 || renderOptions.lineWidth <= 0.0)
  {
    throw UsageError{ "--zoom and --line-width must be positive" };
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

  const auto loadStart = std::chrono::steady_clock::now();
  hair::MeshPreparationOptions preparation;
  preparation.remeshEdgeLength = a.number("--remesh", 0.0);
  const SurfaceSource surface = a.has("--mesh")
    ? SurfaceSource::fromMeshFile(*a.value("--mesh"), preparation, quiet)
    : SurfaceSource::fromParametric(*a.value("--surface"));
  const hair::HairGrower grower = surface.makeGrower(style);
  progress("prepared " + surface.description() + " in " +
    std::to_string(static_cast<int>(millisecondsSince(loadStart))) + " ms");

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
    renderToPng(grower.displayMesh(), groom, renderOptions, *render);
    progress("rendered " + *render + " in " +
      std::to_string(static_cast<int>(millisecondsSince(renderStart))) + " ms");
  }
  return 0;
}
} // namespace follicle::cli
