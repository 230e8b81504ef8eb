// The styling app's stroke benchmark (issues 4, 13 and 15): a recorded 100-stamp stroke across the
// chin of the default head with the default full beard (~107,000 strands), replayed stamp by
// stamp through what the app runs — pick (vtkHairBrushPicker) + stamp (hair::SurfaceBrush) +
// regrow of the changed tiles + rebuild of the changed render chunks (vtkHairTiledStrands) — the
// GL draw excluded. Counters: the share of the groom's points re-built (re-uploaded) per stamp.
// A fast stroke (0.1 s, six mouse events) through the StrokeSampler that spaces its stamps
// along the path, as the app paints it. Frames: the full groom and the painting preview, drawn
// at 1000 × 800 on llvmpipe.
//
// Needs an X display:
//   xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" build/release/tests/benchmarks/bench_stroke
//     --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "OffscreenRender.h"
#include "SessionScene.h"
#include "StrokeSampler.h"
#include "StylingSession.h"

#include "vtkHairTiledStrands.h"

#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include <benchmark/benchmark.h>

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <glm/geometric.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <vector>

namespace
{
struct Bench
{
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  follicle::StylingSession session;
  std::unique_ptr<follicle::SessionScene> scene;
  std::vector<std::array<double, 2>> stroke; ///< display positions of the recorded stroke

  Bench()
  {
    session.reset(follicle::loadMeshSurface(FOLLICLE_MESH_DIR "/head.off"),
      hair::loadStyle(FOLLICLE_DATA_DIR "/styles/full-beard/style.json"));
    follicle::setUpOffscreen(window, 1000, 800);
    window->AddRenderer(renderer);
    scene = std::make_unique<follicle::SessionScene>(renderer);
    scene->rebuild(session);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(-1, 0, 0);
    camera->SetViewUp(0, 1, 0);
    renderer->ResetCamera();
    window->Render();
    // The recorded stroke: 100 cursor positions across the chin and up the left cheek.
    for (int i = 0; i < 100; ++i)
    {
      const double t = i / 99.0;
      const double p[3] = { -7.0, 6.4 + 3.0 * t * t, -2.6 + 5.2 * t };
      renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
      renderer->WorldToDisplay();
      double d[3];
      renderer->GetDisplayPoint(d);
      stroke.push_back({ d[0], d[1] });
    }
  }
};

Bench& bench()
{
  static Bench b;
  return b;
}

void replayStroke(benchmark::State& state, hair::BrushKind kind)
{
  Bench& b = bench();
  hair::BrushSettings& s = b.session.brushSettings();
  s = hair::BrushSettings{};
  s.kind = kind;
  s.radius = 0.8f;
  s.strength = 0.5f;
  s.colour = { 0.8f, 0.2f, 0.1f };
  b.scene->setPreview(true);
  b.scene->strands()->UpdateChunks();
  std::size_t stamp = 0;
  double seconds = 0.0;
  long long rebuilt = 0;
  long long stamps = 0;
  std::optional<glm::vec3> previous;
  b.session.beginStroke();
  for (auto _ : state)
  {
    const auto& at = b.stroke[stamp % b.stroke.size()];
    if (const std::optional<follicle::SurfaceHit> hit = b.scene->pick(at[0], at[1]))
    {
      // One stamp per recorded point, along the stroke at a steady 10 units a second.
      follicle::StrokeStamp one{ *hit, seconds, glm::vec3(0.0f), 10.0f };
      if (previous && glm::length(hit->position - *previous) > 0.0f)
      {
        one.direction = glm::normalize(hit->position - *previous);
      }
      previous = hit->position;
      const follicle::StampResult r = b.session.stamp(one);
      b.scene->tilesChanged(r.tiles);
      rebuilt += b.scene->strands()->UpdateChunks();
    }
    seconds += 0.016;
    ++stamps;
    if (++stamp % b.stroke.size() == 0)
    {
      state.PauseTiming();
      b.session.endStroke(); // a new stroke every 100 stamps, as the recording has
      b.session.beginStroke();
      previous.reset();
      state.ResumeTiming();
    }
  }
  b.session.endStroke();
  const double drawn = static_cast<double>(b.scene->strands()->GetShownPoints());
  b.scene->setPreview(false);
  b.scene->strands()->UpdateChunks();
  const double groom = static_cast<double>(b.scene->strands()->GetShownPoints());
  const double perStamp = stamps > 0 ? static_cast<double>(rebuilt) / stamps : 0.0;
  // Points re-built (and so re-uploaded) per stamp, as a share of the whole groom's points and
  // of the preview's (what is drawn while painting).
  state.counters["upload_of_groom"] = groom > 0 ? perStamp / groom : 0.0;
  state.counters["upload_of_preview"] = drawn > 0 ? perStamp / drawn : 0.0;
  state.counters["strands"] = static_cast<double>(b.session.groom().strandCount());
}

void BM_StampPlacement(benchmark::State& state)
{
  replayStroke(state, hair::BrushKind::Placement);
}
void BM_StampComb(benchmark::State& state)
{
  replayStroke(state, hair::BrushKind::Comb);
}
void BM_StampColour(benchmark::State& state)
{
  replayStroke(state, hair::BrushKind::Colour);
}

/**
 * A fast stroke, as a person paints it: 0.1 s, six mouse events 20 ms apart, across the chin
 * and up the left cheek; the StrokeSampler picks between the events and spaces the stamps every
 * quarter radius along the path. One iteration: the whole stroke, each event's stamps regrown
 * and their chunks rebuilt (as the app does before it draws a frame), then its undo record.
 */
// Smooth and puff work on the comb the comb benchmark left (a uniform comb has nothing to
// smooth); cut and length on the beard's painted length.
void BM_StampSmooth(benchmark::State& state)
{
  replayStroke(state, hair::BrushKind::Smooth);
}
void BM_StampPuff(benchmark::State& state)
{
  replayStroke(state, hair::BrushKind::Puff);
}
void BM_StampCut(benchmark::State& state)
{
  replayStroke(state, hair::BrushKind::Cut);
}
void BM_StampLength(benchmark::State& state)
{
  replayStroke(state, hair::BrushKind::Length);
}

// Issue 15: the curl brush. Its first stroke creates the beard's curl map (outside the timing);
// each stamp then curls the strands of its tiles, a helix around each centre line.
void BM_StampCurl(benchmark::State& state)
{
  replayStroke(state, hair::BrushKind::Curl);
}

void fastStroke(benchmark::State& state, hair::BrushKind kind)
{
  Bench& b = bench();
  hair::BrushSettings& s = b.session.brushSettings();
  s = hair::BrushSettings{};
  s.kind = kind;
  s.radius = 0.8f;
  s.strength = 0.5f;
  s.colour = { 0.8f, 0.2f, 0.1f };
  b.scene->setPreview(true);
  b.scene->strands()->UpdateChunks();
  follicle::StrokeSampler sampler([&b](double x, double y) { return b.scene->pick(x, y); });
  std::size_t stamps = 0;
  std::size_t picks = 0;
  std::size_t strokes = 0;
  for (auto _ : state)
  {
    b.session.beginStroke();
    const auto paint = [&](const std::vector<follicle::StrokeStamp>& spaced)
    {
      const follicle::StampResult r = b.session.stamps(spaced);
      b.scene->tilesChanged(r.tiles);
      b.scene->strands()->UpdateChunks();
      stamps += spaced.size();
    };
    for (int event = 0; event <= 5; ++event)
    {
      const auto& at = b.stroke[static_cast<std::size_t>(event) * 99 / 5];
      const double seconds = 0.02 * event;
      paint(event == 0
          ? sampler.begin(at[0], at[1], seconds, s.radius, kind == hair::BrushKind::Comb)
          : sampler.moveTo(at[0], at[1], seconds));
    }
    paint(sampler.end());
    picks += sampler.picks();
    b.session.endStroke();
    ++strokes;
  }
  b.scene->setPreview(false);
  b.scene->strands()->UpdateChunks();
  state.counters["stamps_per_stroke"] =
    strokes > 0 ? static_cast<double>(stamps) / static_cast<double>(strokes) : 0.0;
  state.counters["picks_per_stroke"] =
    strokes > 0 ? static_cast<double>(picks) / static_cast<double>(strokes) : 0.0;
  state.counters["path_length"] = sampler.pathLength();
}

void BM_FastStrokePlacement(benchmark::State& state)
{
  fastStroke(state, hair::BrushKind::Placement);
}
void BM_FastStrokeComb(benchmark::State& state)
{
  fastStroke(state, hair::BrushKind::Comb);
}

/// One frame of the groom: state.range(0) 1 = the painting preview, 0 = every strand.
void BM_Frame(benchmark::State& state)
{
  Bench& b = bench();
  b.scene->setPreview(state.range(0) != 0);
  b.window->Render(); // uploads once, outside the timing
  vtkCamera* camera = b.renderer->GetActiveCamera();
  for (auto _ : state)
  {
    camera->Azimuth(1.0); // a new view each frame, as while the user works
    b.window->Render();
  }
  state.counters["drawn_points"] = static_cast<double>(b.scene->strands()->GetShownPoints());
  b.scene->setPreview(false);
}
} // namespace

// Wall-clock time: llvmpipe draws on other threads, and the user waits for the wall clock.
BENCHMARK(BM_StampPlacement)->Unit(benchmark::kMillisecond)->Iterations(100)->UseRealTime();
BENCHMARK(BM_StampComb)->Unit(benchmark::kMillisecond)->Iterations(100)->UseRealTime();
BENCHMARK(BM_StampColour)->Unit(benchmark::kMillisecond)->Iterations(100)->UseRealTime();
BENCHMARK(BM_StampSmooth)->Unit(benchmark::kMillisecond)->Iterations(100)->UseRealTime();
BENCHMARK(BM_StampPuff)->Unit(benchmark::kMillisecond)->Iterations(100)->UseRealTime();
BENCHMARK(BM_StampCut)->Unit(benchmark::kMillisecond)->Iterations(100)->UseRealTime();
BENCHMARK(BM_StampLength)->Unit(benchmark::kMillisecond)->Iterations(100)->UseRealTime();
BENCHMARK(BM_StampCurl)->Unit(benchmark::kMillisecond)->Iterations(100)->UseRealTime();
BENCHMARK(BM_FastStrokePlacement)->Unit(benchmark::kMillisecond)->Iterations(10)->UseRealTime();
BENCHMARK(BM_FastStrokeComb)->Unit(benchmark::kMillisecond)->Iterations(10)->UseRealTime();
BENCHMARK(BM_Frame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(10)->UseRealTime();

int main(int argc, char** argv)
{
  if (!std::getenv("DISPLAY"))
  {
    std::fprintf(stderr, "bench_stroke renders: run it under xvfb-run\n");
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
