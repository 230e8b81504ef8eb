#include "SurfaceTexture.h"

#include "hair/mapping/Mapping.h"
#include "hair/style/Image.h"
#include "hair/surface/TriangleMesh.h"

#include <vtkImageData.h>

#include <algorithm>
#include <cmath>

namespace follicle
{
std::vector<glm::vec2> surfaceTextureCoordinates(const hair::TriangleMesh& mesh,
  const hair::ResolvedMapping& mapping)
{
  if (mapping.kind == hair::MappingKind::ExplicitUV ||
    mapping.kind == hair::MappingKind::Parametric)
  {
    return mesh.hasUVs() ? mesh.uvs : std::vector<glm::vec2>{};
  }
  std::vector<glm::vec2> uvs;
  uvs.reserve(mesh.positions.size());
  for (const glm::vec3& p : mesh.positions)
  {
    uvs.push_back(mapping.map(p));
  }
  return uvs;
}

vtkSmartPointer<vtkImageData> toVtkImage(const hair::Image& image)
{
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(image.width(), image.height(), 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(data->GetScalarPointer());
  const int channels = image.channels();
  for (int y = 0; y < image.height(); ++y)
  {
    for (int x = 0; x < image.width(); ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        const float value = image.at(x, y, channels >= 3 ? c : 0);
        const float clamped = std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
        *out++ = static_cast<unsigned char>(std::lround(clamped * 255.0f));
      }
    }
  }
  return data;
}
} // namespace follicle
