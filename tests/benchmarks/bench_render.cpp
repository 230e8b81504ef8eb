// Rendering benchmarks (issue 3): building the strand polydata from a groom, frame times at
// 800 × 800 for VTK's plain lines and for vtkHairStrandActor's Kajiya-Kay on the same polydata,
// the first frame after loading, and frames per second at 100k and 1M strands; and (issue 15)
// frames of the same strands with a thickness map's per-node widths against without; (issue 18)
// Marschner frames with and without self-shadowing, beside Kajiya-Kay.
//
// It renders, so it needs an X display (Debian's VTK 9.1 has no EGL/OSMesa):
//   xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" build/tests/benchmarks/bench_render
//     --benchmark_repetitions=5 --benchmark_report_aggregates_only=true   (one line; medians)
// The machine's other load changes these numbers (llvmpipe renders on every core): note it.
#include "OffscreenRender.h"
#include "vtkHairStrandActor.h"
#include "vtkHairStrandSource.h"

#include "hair/growth/Groom.h"

#include <benchmark/benchmark.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>

#include <glm/geometric.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <string>
#include <utility>

namespace
{
constexpr int kNodes = 16; // 15 segments, as the benchmark
constexpr int kSize = 800;

/**
 * @p strands strands of kNodes nodes over the upper half of a unit sphere, drooping under a
 * fake gravity, coloured by longitude, spread over 16 × 16 tiles as a grown groom's are.
 */
const hair::Groom& groom(int strands)
{
  static std::map<int, hair::Groom> cache;
  auto it = cache.find(strands);
  if (it != cache.end())
  {
    return it->second;
  }
  constexpr int tiles = 16;
  hair::Groom g(kNodes, tiles, tiles, 16);
  const int rings = static_cast<int>(std::sqrt(strands / 4.0));
  const int segments = (strands + rings - 1) / rings;
  const float pi = std::numbers::pi_v<float>;
  int made = 0;
  for (int i = 0; i < rings && made < strands; ++i)
  {
    const float theta = pi * (0.05f + 0.4f * static_cast<float>(i) / static_cast<float>(rings));
    for (int j = 0; j < segments && made < strands; ++j, ++made)
    {
      const float u = static_cast<float>(j) / static_cast<float>(segments);
      const float phi = 2.0f * pi * u;
      const glm::vec3 n(
        std::cos(theta) * std::cos(phi), std::sin(theta), -std::cos(theta) * std::sin(phi));
      const int tileX = std::min(tiles - 1, static_cast<int>(u * tiles));
      const int tileY = std::min(tiles - 1, i * tiles / rings);
      hair::StrandTile& tile = g.tile(static_cast<std::size_t>(tileY * tiles + tileX));
      glm::vec3 p = n;
      glm::vec3 d = n;
      const float step = 0.6f / static_cast<float>(kNodes - 1);
      for (int k = 0; k < kNodes; ++k)
      {
        tile.nodes.push_back(p);
        p += step * d;
        d = glm::normalize(d + glm::vec3(0.0f, -0.25f, 0.0f));
      }
      tile.colours.emplace_back(0.5f + 0.4f * std::cos(phi), 0.3f, 0.2f);
      tile.texels.push_back(static_cast<std::uint32_t>(made));
      tile.lengths.push_back(0.6f);
    }
  }
  return cache.emplace(strands, std::move(g)).first->second;
}

/// groom(@p strands) with a thickness map's widths: roots 0.01 to 0.02 wide (2.5 to 5 pixels
/// at 800 × 800 here), tips a quarter of that.
const hair::Groom& widthGroom(int strands)
{
  static std::map<int, hair::Groom> cache;
  auto it = cache.find(strands);
  if (it != cache.end())
  {
    return it->second;
  }
  hair::Groom g = groom(strands);
  for (std::size_t t = 0; t < g.tileCount(); ++t)
  {
    hair::StrandTile& tile = g.tile(t);
    tile.widths.resize(tile.strandCount());
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      tile.widths[s] = glm::vec2(0.01f + 0.01f * static_cast<float>(s % 7) / 6.0f, 0.25f);
    }
  }
  return cache.emplace(strands, std::move(g)).first->second;
}

/// The polydata of groom(@p strands), or of widthGroom(@p strands), built once.
vtkPolyData* strandData(int strands, bool widths = false)
{
  static std::map<std::pair<int, bool>, vtkSmartPointer<vtkHairStrandSource>> sources;
  auto& source = sources[{ strands, widths }];
  if (!source)
  {
    source = vtkSmartPointer<vtkHairStrandSource>::New();
    source->SetGroom(widths ? &widthGroom(strands) : &groom(strands));
    source->Update();
  }
  return source->GetOutput();
}

bool haveDisplay(benchmark::State& state)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    state.SkipWithError(
      "needs an X display: run under xvfb-run -a -s \"-screen 0 1280x1024x24 -noreset\"");
    return false;
  }
  return true;
}

enum class Drawing
{
  PlainLines,       ///< VTK's own unlit lines in the strands' colours (the old renderer)
  KajiyaKay,        ///< vtkHairStrandActor, Kajiya-Kay
  Flat,             ///< vtkHairStrandActor, flat
  Marschner,        ///< vtkHairStrandActor, Marschner without shadows
  MarschnerShadowed ///< vtkHairStrandActor, Marschner with the key light's self-shadowing
};

/// An 800 × 800 off-screen window showing @p data drawn as @p drawing, framed.
vtkSmartPointer<vtkRenderWindow> makeWindow(vtkPolyData* data, Drawing drawing)
{
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  vtkSmartPointer<vtkActor> actor;
  if (drawing == Drawing::PlainLines)
  {
    actor = vtkSmartPointer<vtkActor>::New();
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(follicle::strand_arrays::kColour);
    mapper->SetColorModeToDirectScalars();
    actor->GetProperty()->LightingOff();
  }
  else
  {
    auto hairActor = vtkSmartPointer<vtkHairStrandActor>::New();
    hairActor->SetShadingMode(drawing == Drawing::Flat ? vtkHairStrandActor::Flat
        : drawing == Drawing::KajiyaKay                ? vtkHairStrandActor::KajiyaKay
                                                       : vtkHairStrandActor::Marschner);
    hairActor->SetShadows(drawing == Drawing::MarschnerShadowed);
    actor = hairActor;
  }
  actor->SetMapper(mapper);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  renderer->SetBackground(0.1, 0.1, 0.12);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(-1.0, 0.3, 0.0);
  camera->SetFocalPoint(0.0, 0.3, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCamera();
  vtkSmartPointer<vtkRenderWindow> window = follicle::makeOffscreenWindow(kSize, kSize);
  window->AddRenderer(renderer);
  return window;
}

/// Renders and waits for the driver to finish (llvmpipe rasterises asynchronously).
void renderAndWait(vtkRenderWindow* window)
{
  window->Render();
  if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window))
  {
    gl->WaitForCompletion();
  }
}

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// First build of 100k strands: fresh arrays (the page faults are the point of this one).
void BM_PolyDataFirstBuild(benchmark::State& state)
{
  const hair::Groom& g = groom(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    auto source = vtkSmartPointer<vtkHairStrandSource>::New();
    source->SetGroom(&g);
    const auto start = std::chrono::steady_clock::now();
    source->Update();
    state.SetIterationTime(secondsSince(start));
    benchmark::DoNotOptimize(source->GetOutput()->GetNumberOfPoints());
  }
  state.counters["strands"] = static_cast<double>(g.strandCount());
}
BENCHMARK(BM_PolyDataFirstBuild)->Arg(100000)->UseManualTime()->Unit(benchmark::kMillisecond);

/// Rebuild after the groom changed in place: the source reuses its buffers and cells.
void BM_PolyDataRebuild(benchmark::State& state)
{
  const hair::Groom& g = groom(static_cast<int>(state.range(0)));
  auto source = vtkSmartPointer<vtkHairStrandSource>::New();
  source->SetGroom(&g);
  source->Update();
  for (auto _ : state)
  {
    source->GroomChanged();
    source->Update();
    benchmark::DoNotOptimize(source->GetOutput()->GetNumberOfPoints());
  }
}
BENCHMARK(BM_PolyDataRebuild)->Arg(100000)->Unit(benchmark::kMillisecond);

/// One frame at 800 × 800 of the same polydata: plain lines (0), Kajiya-Kay (1), Marschner
/// without shadows (2), Marschner with self-shadowing (3), and the same with the camera turning
/// a degree every frame (4), so that the key light turns in the world and the shadow is rebuilt
/// at every frame (what a rotation in the app costs).
void BM_Frame(benchmark::State& state)
{
  if (!haveDisplay(state))
  {
    return;
  }
  const int strands = static_cast<int>(state.range(0));
  const Drawing drawings[] = { Drawing::PlainLines,
    Drawing::KajiyaKay,
    Drawing::Marschner,
    Drawing::MarschnerShadowed,
    Drawing::MarschnerShadowed };
  const Drawing drawing = drawings[state.range(1)];
  const bool turning = state.range(1) == 4;
  vtkSmartPointer<vtkRenderWindow> window = makeWindow(strandData(strands), drawing);
  vtkCamera* camera = window->GetRenderers()->GetFirstRenderer()->GetActiveCamera();
  // Upload and shader compilation happen in the first frame (BM_FirstFrame), not here.
  renderAndWait(window);
  for (auto _ : state)
  {
    if (turning)
    {
      camera->Azimuth(1.0);
    }
    renderAndWait(window);
  }
  state.counters["fps"] =
    benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  const char* labels[] = { "plain VTK lines",
    "Kajiya-Kay",
    "Marschner",
    "Marschner, self-shadowed",
    "Marschner, self-shadowed, light turning" };
  state.SetLabel(labels[state.range(1)]);
}
// Plain lines, Kajiya-Kay and Marschner of the same 100k-strand polydata, back to back in one
// run (issue 18's floors: Marschner ≤ 1.3 × Kajiya-Kay, self-shadowed ≤ 2 ×).
BENCHMARK(BM_Frame)
  ->Args({ 100000, 0 })
  ->Args({ 100000, 1 })
  ->Args({ 100000, 2 })
  ->Args({ 100000, 3 })
  ->Args({ 100000, 4 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime() // llvmpipe draws on its own threads: the main thread's CPU time is not it
  ->MinTime(2.0);
BENCHMARK(BM_Frame)
  ->Args({ 1000000, 0 })
  ->Args({ 1000000, 1 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(2);

/// One frame at 800 × 800 of vtkHairStrandActor, flat (0) or Kajiya-Kay (1), of the 100k
/// strands without (range 2 = 0: one width, 1 pixel) or with per-node widths (1: ribbons).
void BM_FrameWidths(benchmark::State& state)
{
  if (!haveDisplay(state))
  {
    return;
  }
  const int strands = static_cast<int>(state.range(0));
  const Drawing drawing = state.range(1) == 0 ? Drawing::Flat : Drawing::KajiyaKay;
  const bool widths = state.range(2) != 0;
  vtkSmartPointer<vtkRenderWindow> window = makeWindow(strandData(strands, widths), drawing);
  renderAndWait(window);
  for (auto _ : state)
  {
    renderAndWait(window);
  }
  state.counters["fps"] =
    benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(drawing == Drawing::Flat ? "flat" : "Kajiya-Kay") +
    (widths ? ", per-node widths" : ", one width"));
}
// Without and with widths, back to back in one run.
BENCHMARK(BM_FrameWidths)
  ->Args({ 100000, 0, 0 })
  ->Args({ 100000, 0, 1 })
  ->Args({ 100000, 1, 0 })
  ->Args({ 100000, 1, 1 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->MinTime(2.0);

/// Groom loaded → first Kajiya-Kay frame on screen: polydata build, window, upload, compile.
void BM_FirstFrame(benchmark::State& state)
{
  if (!haveDisplay(state))
  {
    return;
  }
  const hair::Groom& g = groom(static_cast<int>(state.range(0)));
  double build = 0.0;
  double frame = 0.0;
  double next = 0.0;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    auto source = vtkSmartPointer<vtkHairStrandSource>::New();
    source->SetGroom(&g);
    source->Update();
    build += secondsSince(start);
    const auto frameStart = std::chrono::steady_clock::now();
    vtkSmartPointer<vtkRenderWindow> window = makeWindow(source->GetOutput(), Drawing::KajiyaKay);
    renderAndWait(window);
    frame += secondsSince(frameStart);
    state.SetIterationTime(secondsSince(start));
    state.PauseTiming();
    const auto nextStart = std::chrono::steady_clock::now();
    renderAndWait(window);
    next += secondsSince(nextStart);
    state.ResumeTiming();
  }
  // Where the time goes: the build, the first frame (window, upload, compile, draw), and a
  // second frame for comparison (the draw alone).
  const double n = static_cast<double>(state.iterations());
  state.counters["build_ms"] = 1e3 * build / n;
  state.counters["first_frame_ms"] = 1e3 * frame / n;
  state.counters["second_frame_ms"] = 1e3 * next / n;
}
BENCHMARK(BM_FirstFrame)
  ->Arg(100000)
  ->UseManualTime()
  ->Unit(benchmark::kMillisecond)
  ->Iterations(1);
} // namespace

BENCHMARK_MAIN();
