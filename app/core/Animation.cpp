#include "Animation.h"

#include "FrameSequence.h"
#include "StylingSession.h"

#include "hair/core/Error.h"

#include "MeshFiles.h"

namespace follicle
{
std::shared_ptr<const Animation> Animation::load(const std::string& pattern,
  const SessionSurface& surface)
{
  if (surface.parametric)
  {
    throw hair::Error(pattern + ": an animation needs a mesh opened from a file, not the " +
      "parametric surface " + surface.description);
  }
  // LoadRequest::surfaceKey(): a mesh's is its path, a volume's "volume:…", a surface's
  // "surface:…"; a mesh opened without a request (loadMeshSurface) has its path as description.
  const std::string& rest = surface.source.empty() ? surface.description : surface.source;
  if (rest.rfind("volume:", 0) == 0 || rest.rfind("surface:", 0) == 0 ||
    (surface.source.empty() && rest.find(" @ ") != std::string::npos))
  {
    throw hair::Error(
      pattern + ": an animation needs a mesh opened from a file, not " + surface.description);
  }
  auto animation = std::make_shared<Animation>();
  animation->pattern_ = pattern;
  animation->restFile_ = rest;
  const AnimationFrames frames(pattern);
  const FrameBinding binding(readMeshFile(rest), surface.mesh);
  animation->poses_.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    animation->names_.push_back(frames.name(i));
    animation->poses_.push_back(binding.pose(frames.surface(i)));
  }
  return animation;
}
} // namespace follicle
