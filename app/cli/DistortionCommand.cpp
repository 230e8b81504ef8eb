#include "DistortionCommand.h"

#include "CommandLine.h"
#include "SurfaceSource.h"

#include "hair/analysis/Statistics.h"
#include "hair/core/Error.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/MeshIO.h"
#include "hair/mapping/Atlas.h"
#include "hair/mapping/AutoUv.h"
#include "hair/mapping/Distortion.h"
#include "hair/mapping/Mapping.h"
#include "hair/style/Style.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/ParametricSurface.h"

#include "HeatMap.h"
#include "MeshFiles.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

namespace follicle::cli
{
namespace
{
struct DistortionArguments
{
  std::optional<std::string> mesh;
  std::optional<std::string> surface;
  hair::ParametricParameters dimensions; ///< --radius, --radii, --height, --major/minor-radius
  std::optional<std::string> mapping;
  std::optional<std::string> report;
  std::optional<std::string> faces;
  std::optional<std::string> heatmap;
  std::string metric = "area";
  ImageSize size;
  std::string view; ///< empty: the surface's default view
  std::optional<std::string> saveMesh;
  bool compare = false;
  std::optional<std::string> meshDir;
  std::optional<std::string> outDir;
  int arapMaxFaces = 2147483647;
  bool quiet = false;
};

/// A surface to measure: a prepared mesh, or a parametric surface's tessellation.
struct Subject
{
  std::string name;
  hair::TriangleMesh mesh; ///< uvs = the surface's parameters when parametric
  bool parametric = false;
  std::shared_ptr<const hair::ParametricSurface> surface; ///< the parametric surface, or null
};

Subject loadMesh(const std::string& path, bool quiet)
{
  Subject s;
  s.name = std::filesystem::path(path).filename().string();
  hair::MeshPreparationReport report;
  s.mesh = hair::prepareMesh(follicle::readMeshFile(path), {}, &report);
  if (!quiet)
  {
    for (const std::string& warning : report.warnings)
    {
      std::cerr << "follicle-cli: " << path << ": warning: " << warning << '\n';
    }
  }
  return s;
}

Subject loadParametric(const std::string& name, const hair::ParametricParameters& dimensions)
{
  Subject s;
  s.name = "parametric " + name;
  s.surface = openParametric(name, dimensions, nullptr);
  s.mesh = s.surface->tessellate(96, 48);
  s.parametric = true;
  return s;
}

/// The summary of @p report as (quantity, value) rows, for a CSV or markdown report.
std::vector<std::pair<std::string, std::string>> summaryRows(const hair::DistortionReport& r,
  const Subject& subject,
  const std::string& mapping)
{
  const auto number = [](double v)
  {
    if (!std::isfinite(v))
    {
      return std::string("nan");
    }
    std::ostringstream out;
    out << std::setprecision(9) << v;
    return out.str();
  };
  std::vector<std::pair<std::string, std::string>> rows;
  rows.emplace_back("surface", subject.name);
  if (subject.surface)
  {
    rows.emplace_back("surface_kind", subject.surface->name());
    const hair::ParametricParameters p = subject.surface->parameters();
    const auto add = [&rows, &number](const char* name, const std::optional<float>& v)
    {
      if (v)
      {
        rows.emplace_back(name, number(static_cast<double>(*v)));
      }
    };
    add("radius", p.radius);
    if (p.radii)
    {
      add("radii_x", p.radii->x);
      add("radii_y", p.radii->y);
      add("radii_z", p.radii->z);
    }
    add("height", p.height);
    add("major_radius", p.majorRadius);
    add("minor_radius", p.minorRadius);
    const std::optional<double> analytic = subject.surface->analyticAreaRatio();
    rows.emplace_back("analytic_area_ratio_max_over_min", analytic ? number(*analytic) : "nan");
  }
  rows.emplace_back("mapping", mapping);
  rows.emplace_back("faces", std::to_string(r.faces));
  rows.emplace_back("surface_area", number(r.surfaceArea));
  rows.emplace_back("texture_area", number(r.textureArea));
  rows.emplace_back("area_log2_abs_mean", number(r.areaLog2Abs.mean));
  rows.emplace_back("area_log2_abs_p95", number(r.areaLog2Abs.p95));
  rows.emplace_back("area_ratio_max_over_min", number(r.areaRatioMaxOverMin));
  rows.emplace_back("stretch_l2_norm", number(r.stretchL2Norm));
  rows.emplace_back("stretch_l2_p95", number(r.stretchL2Summary.p95));
  rows.emplace_back("stretch_linf_max", number(r.stretchLinfSummary.max));
  rows.emplace_back("angle_mean", number(r.angleSummary.mean));
  rows.emplace_back("angle_p95", number(r.angleSummary.p95));
  rows.emplace_back("texel_coverage", number(r.texelCoverage));
  rows.emplace_back("degenerate_faces", std::to_string(r.degenerateFaces));
  rows.emplace_back("flipped_faces", std::to_string(r.flippedFaces));
  rows.emplace_back("overlapping_faces", std::to_string(r.overlappingFaces));
  return rows;
}

/// The report --report writes: JSON, or by extension CSV (quantity,value) or a markdown table.
std::string reportText(const hair::DistortionReport& r,
  const Subject& subject,
  const std::string& mapping,
  const std::string& path)
{
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".csv" || extension == ".md")
  {
    const bool csv = extension == ".csv";
    std::ostringstream out;
    out << (csv ? "quantity,value\n" : "| quantity | value |\n| --- | ---: |\n");
    for (const auto& [name, value] : summaryRows(r, subject, mapping))
    {
      if (csv)
      {
        const bool quote = value.find_first_of(",\"") != std::string::npos;
        std::string escaped;
        for (const char c : value)
        {
          escaped += c == '"' ? std::string("\"\"") : std::string(1, c);
        }
        out << name << ',' << (quote ? "\"" + escaped + "\"" : value) << '\n';
      }
      else
      {
        out << "| " << name << " | " << value << " |\n";
      }
    }
    return out.str();
  }
  return hair::distortionToJson(r, subject.name, mapping, subject.surface.get());
}

const char* const kMappingNames = "cylindrical|spherical|uv|parametric|lscm|arap|atlas";

/// The mesh whose texture coordinates are measured (the subject's, or one with auto UVs) and
/// the resolved mapping.
struct Mapped
{
  hair::TriangleMesh mesh;
  hair::ResolvedMapping mapping;
  double milliseconds = 0.0; ///< computing automatic UVs
  std::string note;          ///< what making them did, for stderr
};

std::string fixed(double v, int digits)
{
  if (!std::isfinite(v))
  {
    return "–";
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

Mapped applyMapping(const Subject& subject, const std::string& name)
{
  Mapped m;
  hair::MappingParameters parameters;
  if (name == "cylindrical" || name == "spherical")
  {
    parameters.kind =
      name == "cylindrical" ? hair::MappingKind::Cylindrical : hair::MappingKind::Spherical;
    m.mesh = subject.mesh;
  }
  else if (name == "uv")
  {
    if (subject.parametric || !subject.mesh.hasUVs())
    {
      throw hair::Error(
        subject.name + ": mapping 'uv' needs a mesh file with texture coordinates (OBJ)");
    }
    parameters.kind = hair::MappingKind::ExplicitUV;
    m.mesh = subject.mesh;
  }
  else if (name == "parametric")
  {
    if (!subject.parametric)
    {
      throw hair::Error(subject.name + ": mapping 'parametric' needs --surface NAME, not a mesh");
    }
    parameters.kind = hair::MappingKind::Parametric;
    m.mesh = subject.mesh;
  }
  else if (name == "atlas" || name == "atlas-arap")
  {
    // atlas-arap: --compare's row of the atlas flattened with ARAP rather than LSCM.
    hair::AtlasParameters atlasParameters;
    if (name == "atlas-arap")
    {
      atlasParameters.flattening = hair::AtlasFlattening::Arap;
    }
    hair::AtlasReport report;
    m.mesh = hair::computeAtlas(subject.mesh, atlasParameters, &report).mesh;
    m.milliseconds = report.totalMs;
    std::ostringstream note;
    note << "atlas of " << report.charts << " charts, " << report.seamEdges
         << " seam edges, packing share " << fixed(report.packedShare, 3) << ", in "
         << fixed(report.totalMs, 0) << " ms (charting " << fixed(report.chartingMs, 0)
         << ", flattening " << fixed(report.flatteningMs, 0) << ", packing "
         << fixed(report.packingMs, 0) << ")";
    m.note = note.str();
    parameters.kind = hair::MappingKind::Atlas;
  }
  else if (const auto method = hair::parseAutoUvMethod(name))
  {
    hair::AutoUvReport report;
    m.mesh = hair::computeAutoUvs(subject.mesh, *method, &report);
    m.milliseconds = report.milliseconds;
    parameters.kind = hair::MappingKind::ExplicitUV;
  }
  else
  {
    throw hair::Error("unknown mapping '" + name + "'; expected " + kMappingNames);
  }
  m.mapping = hair::resolveMapping(parameters, m.mesh);
  return m;
}

std::optional<HeatMapMetric> parseMetric(const std::string& name)
{
  if (name == "area")
  {
    return HeatMapMetric::AreaLog2;
  }
  if (name == "l2")
  {
    return HeatMapMetric::StretchL2;
  }
  if (name == "linf")
  {
    return HeatMapMetric::StretchLinf;
  }
  if (name == "angle")
  {
    return HeatMapMetric::Angle;
  }
  if (name == "folds")
  {
    return HeatMapMetric::Folds;
  }
  return std::nullopt;
}

/// Density RMSE (relative, per block of texels) of uniform fur on @p mesh under @p mapping
/// (cylindrical or atlas) in @p mode, about 100,000 strands either way.
hair::DensityStatistics uniformFurDensity(const hair::TriangleMesh& mesh,
  hair::MappingKind mapping,
  hair::DensityMode mode)
{
  hair::Style style = hair::makeEmptyStyle(256);
  for (int y = 0; y < 256; ++y)
  {
    for (int x = 0; x < 256; ++x)
    {
      style.placement.image.at(x, y, 0) = 1.0f;
      style.placement.image.at(x, y, 1) = 1.0f;
    }
  }
  style.mapping.kind = mapping;
  style.growth.maxLength = 0.01f;
  style.growth.segments = 3;
  style.growth.densityMode = mode;
  style.growth.maxDensity = mode == hair::DensityMode::PerArea
    ? static_cast<float>(100000.0 / hair::surfaceArea(mesh))
    : 2.0f;
  const hair::HairGrower grower(mesh, style);
  const hair::Groom groom = grower.grow();
  hair::StatisticsOptions options;
  options.roots = false;
  return hair::computeStatistics(groom, grower, options).density;
}

int runCompare(const DistortionArguments& a, bool quiet)
{
  const int arapMaxFaces = a.arapMaxFaces;
  if (!a.meshDir || !a.outDir)
  {
    throw UsageError{ "--compare needs --mesh-dir DIR and --out-dir DIR" };
  }
  const std::filesystem::path meshDir = *a.meshDir;
  const std::filesystem::path outDir = *a.outDir;
  if (!std::filesystem::is_directory(outDir))
  {
    throw hair::Error(outDir.string() + ": no such folder");
  }
  std::vector<Subject> subjects;
  for (const char* file : { "bunny00.off", "head.off", "torus_quad.off", "nefertiti.off" })
  {
    subjects.push_back(loadMesh((meshDir / file).string(), true));
  }
  subjects.push_back(loadParametric("torus", {}));
  subjects.push_back(loadParametric("sphere", {}));

  std::ostringstream md;
  std::ostringstream json;
  md << "| surface | mapping | faces | mean \\|log2 area\\| | p95 \\|log2 area\\| | area max/min | "
        "L2 stretch | p95 L2 | max L∞ | mean angle | p95 angle | coverage | flipped | overlapping "
        "|\n"
     << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
        "| ---: |\n";
  json << "[\n";
  bool first = true;
  for (const Subject& subject : subjects)
  {
    std::vector<std::string> mappings = { "cylindrical", "spherical" };
    if (subject.parametric)
    {
      mappings.emplace_back("parametric");
    }
    else if (subject.mesh.hasUVs())
    {
      mappings.emplace_back("uv");
    }
    mappings.emplace_back("lscm");
    if (subject.mesh.faces.size() <= static_cast<std::size_t>(arapMaxFaces))
    {
      mappings.emplace_back("arap");
    }
    else
    {
      md << "| " << subject.name << " | arap | " << subject.mesh.faces.size()
         << " | skipped: more faces than --arap-max-faces ||||||||||||\n";
    }
    mappings.emplace_back("atlas");
    mappings.emplace_back("atlas-arap");
    for (const std::string& name : mappings)
    {
      std::optional<Mapped> mapped;
      std::string failure;
      try
      {
        mapped = applyMapping(subject, name);
      }
      catch (const hair::Error& e)
      {
        failure = e.what();
      }
      if (!mapped)
      {
        if (!quiet)
        {
          std::cerr << "follicle-cli: " << subject.name << " / " << name << ": " << failure << '\n';
        }
        md << "| " << subject.name << " | " << name << " | " << subject.mesh.faces.size()
           << " | n/a: " << failure << " ||||||||||||\n";
        continue;
      }
      const hair::DistortionReport r = hair::computeDistortion(mapped->mesh, mapped->mapping);
      md << "| " << subject.name << " | " << name << " | " << r.faces << " | "
         << fixed(r.areaLog2Abs.mean, 3) << " | " << fixed(r.areaLog2Abs.p95, 3) << " | "
         << fixed(r.areaRatioMaxOverMin, 3) << " | " << fixed(r.stretchL2Norm, 3) << " | "
         << fixed(r.stretchL2Summary.p95, 3) << " | " << fixed(r.stretchLinfSummary.max, 2) << " | "
         << fixed(r.angleSummary.mean, 3) << " | " << fixed(r.angleSummary.p95, 3) << " | "
         << fixed(r.texelCoverage, 3) << " | " << r.flippedFaces << " | " << r.overlappingFaces
         << " |\n";
      json << (first ? "" : ",\n")
           << hair::distortionToJson(r, subject.name, name, subject.surface.get());
      first = false;
      if (!quiet)
      {
        std::cerr << "follicle-cli: " << subject.name << " / " << name << " done\n";
      }
    }
  }
  json << "]\n";
  md << "\nThe parametric surfaces, tessellated 96 × 48:";
  const char* separator = " ";
  for (const Subject& subject : subjects)
  {
    if (subject.surface)
    {
      const std::optional<double> analytic = subject.surface->analyticAreaRatio();
      md << separator << hair::describeParametricSurface(*subject.surface)
         << (analytic ? ", analytic area max/min (R + r)/(R − r) = " + fixed(*analytic, 3) : "");
      separator = "; ";
    }
  }
  md << ".\n";

  // The density modes, measured: uniform fur on the bunny, cylindrical and on its atlas.
  const Subject& bunny = subjects.front();
  md << "\n| density mode on " << bunny.name
     << " | strands | block (texels) | "
        "relative RMSE of achieved vs requested density per unit area |\n| --- | ---: | ---: | "
        "---: |\n";
  std::ostringstream densityJson;
  densityJson << "{\n";
  bool firstDensity = true;
  for (const hair::MappingKind kind : { hair::MappingKind::Cylindrical, hair::MappingKind::Atlas })
  {
    for (const hair::DensityMode mode : { hair::DensityMode::PerTexel, hair::DensityMode::PerArea })
    {
      const hair::DensityStatistics d = uniformFurDensity(bunny.mesh, kind, mode);
      // The cylindrical rows keep their names (per_texel, per_area); the atlas's are prefixed.
      const std::string name = std::string(kind == hair::MappingKind::Atlas ? "atlas_" : "") +
        (mode == hair::DensityMode::PerArea ? "per_area" : "per_texel");
      md << "| " << name << (kind == hair::MappingKind::Atlas ? "" : " (cylindrical)") << " | "
         << static_cast<long>(std::lround(d.achievedPerArea * hair::surfaceArea(bunny.mesh)))
         << " | " << d.blockTexels << " | " << fixed(d.rmseRelative, 3) << " |\n";
      densityJson << (firstDensity ? "" : ",\n") << R"(  ")" << name << R"(": { "rmse_relative": )"
                  << d.rmseRelative << R"(, "block_texels": )" << d.blockTexels << R"(, "blocks": )"
                  << d.blocks << " }";
      firstDensity = false;
    }
  }
  densityJson << "\n}\n";
  hair::writeFileAtomically(outDir / "density.json", densityJson.str());
  hair::writeFileAtomically(outDir / "distortion.md", md.str());
  hair::writeFileAtomically(outDir / "distortion.json", json.str());
  return 0;
}

int runDistortion(const DistortionArguments& a)
{
  const bool quiet = a.quiet;
  if (a.compare)
  {
    return runCompare(a, quiet);
  }
  if (a.mesh.has_value() == a.surface.has_value())
  {
    throw UsageError{ "give exactly one of --mesh FILE and --surface NAME" };
  }
  if (!a.mapping)
  {
    throw UsageError{ "--mapping is required (" + std::string(kMappingNames) + ")" };
  }
  const std::string& mappingName = *a.mapping;
  if (mappingName != "cylindrical" && mappingName != "spherical" && mappingName != "uv" &&
    mappingName != "parametric" && mappingName != "atlas" && !hair::parseAutoUvMethod(mappingName))
  {
    throw hair::Error("unknown mapping '" + mappingName + "'; expected " + kMappingNames);
  }
  HeatMapOptions heatOptions;
  heatOptions.metric = *parseMetric(a.metric);
  heatOptions.width = a.size.width;
  heatOptions.height = a.size.height;

  if (!a.surface && !a.dimensions.setNames().empty())
  {
    throw UsageError{ "a surface's dimensions (--radius, --radii, --height, --major-radius, "
                      "--minor-radius) need --surface NAME" };
  }
  const Subject subject =
    a.mesh ? loadMesh(*a.mesh, quiet) : loadParametric(*a.surface, a.dimensions);
  heatOptions.view = !a.view.empty() ? a.view
    : subject.surface                ? subject.surface->defaultView()
                                     : std::string("front");
  const Mapped mapped = applyMapping(subject, mappingName);
  if (!quiet && !mapped.note.empty())
  {
    std::cerr << "follicle-cli: " << subject.name << ": " << mapped.note << '\n';
  }
  const auto start = std::chrono::steady_clock::now();
  const hair::DistortionReport report = hair::computeDistortion(mapped.mesh, mapped.mapping);
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!quiet)
  {
    std::cerr << "follicle-cli: " << subject.name << " under " << mappingName
              << ": mean |log2 area| " << report.areaLog2Abs.mean << ", L2 stretch "
              << report.stretchL2Norm << ", mean angle distortion " << report.angleSummary.mean
              << ", " << report.flippedFaces << " flipped and " << report.overlappingFaces
              << " overlapping faces (" << ms << " ms)\n";
  }
  if (const auto& path = a.report)
  {
    hair::writeFileAtomically(*path, reportText(report, subject, mappingName, *path));
  }
  if (const auto& path = a.faces)
  {
    hair::writeFileAtomically(*path, hair::distortionFacesToCsv(report));
  }
  if (const auto& path = a.saveMesh)
  {
    if (!mapped.mesh.hasUVs())
    {
      throw hair::Error(*path + ": mapping '" + mappingName +
        "' gives no per-vertex texture coordinates to save; use lscm, arap, atlas or uv");
    }
    hair::writeObj(mapped.mesh, *path);
  }
  if (const auto& path = a.heatmap)
  {
    renderHeatMapToPng(mapped.mesh, report, heatOptions, *path);
  }
  return 0;
}
} // namespace

Command addDistortionCommand(CLI::App& cli)
{
  auto a = std::make_shared<DistortionArguments>();
  CLI::App* app = cli.add_subcommand(
    "distortion", "measure a mapping's distortion on a surface, or compare all mappings");
  app->footer(
    "usage: follicle-cli distortion (--mesh FILE | --surface NAME) --mapping NAME [OPTIONS]\n"
    "       follicle-cli distortion --compare --mesh-dir DIR --out-dir DIR");
  app->add_option("--mesh", a->mesh, "the mesh: OBJ (with UVs), PLY, STL, VTP or OFF");
  addParametricOptions(*app, a->surface, a->dimensions);
  app->add_option("--mapping",
    a->mapping,
    std::string(kMappingNames) +
      " (uv: the mesh's own texture coordinates; parametric: a --surface's own (u, v); lscm, "
      "arap: automatic UVs, closed meshes cut along a seam first; atlas: charts of low stretch "
      "packed with a gutter, default parameters)");
  app->add_option("--report",
    a->report,
    "write the summaries (area-weighted mean, 95th percentile, max) and, for a --surface, its "
    "dimensions and analytic area max/min: JSON, or CSV (.csv) or a markdown table (.md)");
  app->add_option("--faces", a->faces, "write the per-face metrics as CSV");
  app->add_option("--heatmap",
    a->heatmap,
    "render one per-face metric on the surface with a colour legend (PNG)");
  app
    ->add_option("--metric",
      a->metric,
      "area|l2|linf|angle|folds for --heatmap (default area: log2 of the normalised texture area "
      "over surface area)")
    ->check(CLI::IsMember({ "area", "l2", "linf", "angle", "folds" }));
  addSizeOption(*app, a->size, "heat map size");
  addViewOption(*app, a->view);
  app->add_option("--save-mesh",
    a->saveMesh,
    "write the mesh with the mapping's texture coordinates as OBJ (lscm, arap, atlas, uv)");
  app->add_flag("--compare",
    a->compare,
    "every mapping on bunny00.off, head.off, torus_quad.off, nefertiti.off (from --mesh-dir), "
    "the parametric torus and sphere: writes distortion.md and distortion.json into --out-dir, "
    "with the bunny's density RMSE per texel and per area (cylindrical and atlas)");
  app->add_option("--mesh-dir", a->meshDir, "--compare: the folder of the test meshes");
  app->add_option("--out-dir", a->outDir, "--compare: the folder to write into");
  app
    ->add_option("--arap-max-faces",
      a->arapMaxFaces,
      "--compare: skip ARAP on meshes with more faces (it takes a while)")
    ->check(CLI::NonNegativeNumber);
  app->add_flag("--quiet", a->quiet, "no progress on stderr");
  return { app, [a] { return runDistortion(*a); } };
}
} // namespace follicle::cli
