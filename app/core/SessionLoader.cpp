#include "SessionLoader.h"

#include "hair/io/StyleIO.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <utility>
#include <vector>

namespace follicle
{
namespace
{
/// The shortest text that reads back as the same float (the isovalue in a surface key).
std::string floatText(float value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(value));
  return text;
}

LoadOutcome endedWithout(LoadStatus status, std::string error = {})
{
  LoadOutcome outcome;
  outcome.status = status;
  outcome.error = std::move(error);
  return outcome;
}

/// The dimensions of the parametric surface @p request names: @p style's when it names the same
/// kind ("surface" in the style file), else the defaults.
hair::ParametricParameters parametricDimensions(const LoadRequest& request,
  const hair::Style& style)
{
  return style.surface && style.surface->kind == request.surface ? style.surface->parameters
                                                                 : hair::ParametricParameters{};
}

SessionSurface loadSurface(const LoadRequest& request, const hair::Style& style)
{
  const bool parametric = request.volume.empty() && request.mesh.empty();
  if (request.sameSurface && request.sameSurface->source == request.surfaceKey() &&
    (!parametric ||
      (request.sameSurface->parametric &&
        request.sameSurface->parametric->parameters() ==
          hair::makeParametricSurface(request.surface, parametricDimensions(request, style))
            ->parameters())))
  {
    return request.sameSurface->share();
  }
  SessionSurface surface;
  if (!request.volume.empty())
  {
    surface = loadVolumeSurface(request.volume, request.iso);
  }
  else if (!request.mesh.empty())
  {
    surface = loadMeshSurface(request.mesh);
  }
  else
  {
    surface = parametricSurface(request.surface, parametricDimensions(request, style));
  }
  surface.source = request.surfaceKey();
  return surface;
}
} // namespace

std::string LoadRequest::surfaceKey() const
{
  if (!volume.empty())
  {
    return "volume:" + floatText(iso) + "@" + volume;
  }
  if (!mesh.empty())
  {
    return mesh;
  }
  return "surface:" + surface;
}

LoadRequest LoadRequest::fromSurfaceKey(const std::string& key)
{
  LoadRequest request;
  if (key.rfind("surface:", 0) == 0)
  {
    request.surface = key.substr(8);
  }
  else if (key.rfind("volume:", 0) == 0)
  {
    const std::string rest = key.substr(7);
    const std::size_t at = rest.find('@');
    request.iso = std::strtof(rest.substr(0, at).c_str(), nullptr);
    request.volume = at == std::string::npos ? std::string() : rest.substr(at + 1);
  }
  else
  {
    request.mesh = key;
  }
  return request;
}

LoadOutcome loadSession(const LoadRequest& request,
  int threads,
  const std::atomic<bool>& cancel,
  const LoadProgress& progress)
{
  const auto report = [&progress](int percent)
  {
    if (progress)
    {
      progress(percent);
    }
  };
  LoadOutcome outcome;
  try
  {
    // The style first: its "surface" gives a parametric surface's dimensions.
    outcome.style = std::make_unique<hair::Style>(
      request.style.empty() ? hair::makeEmptyStyle(256) : hair::loadStyle(request.style));
    outcome.surface = loadSurface(request, *outcome.style);
    report(10);
    outcome.grower = makeGrower(outcome.surface, *outcome.style);
    report(20);
    outcome.groom = outcome.grower->emptyGroom();
    const std::size_t tiles = outcome.groom.tileCount();
    const std::size_t batch = std::max<std::size_t>(16, tiles / 40);
    for (std::size_t first = 0; first < tiles; first += batch)
    {
      if (cancel.load())
      {
        return endedWithout(LoadStatus::Cancelled);
      }
      const std::size_t end = std::min(tiles, first + batch);
      std::vector<std::size_t> ids(end - first);
      for (std::size_t t = first; t < end; ++t)
      {
        ids[t - first] = t;
      }
      outcome.grower->regrowTiles(outcome.groom, ids, threads);
      report(20 + static_cast<int>(80 * end / tiles));
    }
    outcome.status = LoadStatus::Loaded;
  }
  catch (const std::exception& e)
  {
    return endedWithout(LoadStatus::Failed, e.what());
  }
  return outcome;
}

void adoptLoaded(StylingSession& session, LoadOutcome&& outcome, const LoadRequest& request)
{
  session.adopt(std::move(outcome.surface),
    std::move(outcome.style),
    std::move(outcome.grower),
    std::move(outcome.groom));
  session.setStylePath(request.style);
}

SessionLoader::~SessionLoader()
{
  cancel();
  wait();
}

bool SessionLoader::start(LoadRequest request,
  int threads,
  LoadProgress progress,
  Finished finished)
{
  if (running_.exchange(true))
  {
    return false;
  }
  wait(); // the previous worker has run `finished`; join it
  cancel_.store(false);
  worker_ = std::thread(
    [this,
      request = std::move(request),
      threads,
      progress = std::move(progress),
      finished = std::move(finished)]
    {
      LoadOutcome outcome = loadSession(request, threads, cancel_, progress);
      // Not running any more before `finished` runs: whoever it tells may start the next load
      // at once (start() then joins this thread, which only has `finished` left to run).
      running_.store(false);
      if (finished)
      {
        finished(std::move(outcome));
      }
    });
  return true;
}

void SessionLoader::wait()
{
  if (worker_.joinable() && worker_.get_id() != std::this_thread::get_id())
  {
    worker_.join();
  }
}
} // namespace follicle
