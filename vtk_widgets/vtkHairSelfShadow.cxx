#include "vtkHairSelfShadow.h"
#include "vtkHairStrandSource.h" // for the array names

#include "hair/core/Error.h"
#include "hair/render/OpacityShadow.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

vtkStandardNewMacro(vtkHairSelfShadow);

vtkHairSelfShadow::vtkHairSelfShadow() = default;
vtkHairSelfShadow::~vtkHairSelfShadow() = default;

void vtkHairSelfShadow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Casters: " << this->Casters.size() << "\n";
  os << indent << "Columns: " << this->Columns << "\n";
  os << indent << "Slices: " << this->Slices << "\n";
  os << indent << "Opacity: " << this->Opacity << "\n";
  os << indent << "Frozen: " << (this->Frozen ? "on" : "off") << "\n";
  os << indent << "Builds: " << this->Builds << "\n";
}

void vtkHairSelfShadow::AddCaster(vtkAlgorithm* producer)
{
  if (producer &&
    std::find(this->Casters.begin(), this->Casters.end(), producer) == this->Casters.end())
  {
    this->Casters.emplace_back(producer);
    this->Modified();
  }
}

void vtkHairSelfShadow::RemoveAllCasters()
{
  if (!this->Casters.empty())
  {
    this->Casters.clear();
    this->Modified();
  }
}

namespace
{
vtkPolyData* outputOf(vtkAlgorithm* producer)
{
  return vtkPolyData::SafeDownCast(producer->GetOutputDataObject(0));
}

/// Points as float triples (a copy only where they are not floats already).
std::span<const glm::vec3> floatPoints(vtkPolyData* data, std::vector<glm::vec3>& copy)
{
  vtkPoints* points = data->GetPoints();
  const vtkIdType count = points ? points->GetNumberOfPoints() : 0;
  if (count == 0)
  {
    return {};
  }
  if (auto* floats = vtkFloatArray::SafeDownCast(points->GetData()))
  {
    if (floats->GetNumberOfComponents() == 3)
    {
      return { reinterpret_cast<const glm::vec3*>(floats->GetPointer(0)),
        static_cast<std::size_t>(count) };
    }
  }
  copy.resize(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    copy[static_cast<std::size_t>(i)] =
      glm::vec3(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  }
  return copy;
}
} // namespace

void vtkHairSelfShadow::GetCasterBounds(double bounds[6])
{
  vtkMath::UninitializeBounds(bounds);
  bool any = false;
  for (const auto& caster : this->Casters)
  {
    if (!this->Frozen)
    {
      caster->Update();
    }
    vtkPolyData* data = outputOf(caster);
    if (!data || data->GetNumberOfPoints() == 0)
    {
      continue;
    }
    double own[6];
    data->GetBounds(own);
    for (std::size_t lo = 0; lo < 6; lo += 2)
    {
      bounds[lo] = any ? std::min(bounds[lo], own[lo]) : own[lo];
      bounds[lo + 1] = any ? std::max(bounds[lo + 1], own[lo + 1]) : own[lo + 1];
    }
    any = true;
  }
}

bool vtkHairSelfShadow::Update(const double towardsLight[3], double width)
{
  if (this->Frozen && this->Shadow)
  {
    return false;
  }
  std::vector<unsigned long long> from;
  for (const auto& caster : this->Casters)
  {
    caster->Update();
    vtkPolyData* data = outputOf(caster);
    from.push_back(reinterpret_cast<std::uintptr_t>(data));
    vtkDataArray* widths =
      data ? data->GetPointData()->GetArray(follicle::strand_arrays::kWidth) : nullptr;
    from.push_back(data && data->GetPoints() ? data->GetPoints()->GetMTime() : 0);
    from.push_back(data && data->GetLines() ? data->GetLines()->GetMTime() : 0);
    from.push_back(widths ? widths->GetMTime() : 0);
  }
  if (this->Shadow && from == this->BuiltFrom && width == this->BuiltWidth &&
    std::equal(towardsLight, towardsLight + 3, this->BuiltLight) &&
    this->BuiltSettings == this->GetMTime())
  {
    return false;
  }
  // Every caster's polylines, one after another.
  std::vector<glm::vec3> points;
  std::vector<std::size_t> offsets;
  std::vector<float> widths;
  bool anyWidths = false;
  for (const auto& caster : this->Casters)
  {
    vtkPolyData* data = outputOf(caster);
    if (!data || !data->GetLines())
    {
      continue;
    }
    std::vector<glm::vec3> copy;
    const std::span<const glm::vec3> own = floatPoints(data, copy);
    vtkDataArray* ownWidths = data->GetPointData()->GetArray(follicle::strand_arrays::kWidth);
    anyWidths = anyWidths || ownWidths != nullptr;
    vtkCellArray* lines = data->GetLines();
    const vtkIdType cells = lines->GetNumberOfCells();
    for (vtkIdType c = 0; c < cells; ++c)
    {
      vtkIdType count = 0;
      const vtkIdType* ids = nullptr;
      lines->GetCellAtId(c, count, ids);
      offsets.push_back(points.size());
      for (vtkIdType k = 0; k < count; ++k)
      {
        const auto id = static_cast<std::size_t>(ids[k]);
        points.push_back(own[id]);
        const float w = ownWidths ? static_cast<float>(ownWidths->GetTuple1(ids[k])) : 0.0f;
        widths.push_back(w > 0.0f ? w : static_cast<float>(width));
      }
    }
  }
  offsets.push_back(points.size());
  hair::OpacityShadowOptions options;
  options.columns = this->Columns;
  options.slices = this->Slices;
  options.opacity = static_cast<float>(this->Opacity);
  const glm::vec3 light(static_cast<float>(towardsLight[0]),
    static_cast<float>(towardsLight[1]),
    static_cast<float>(towardsLight[2]));
  this->Shadow = std::make_unique<hair::OpacityShadow>(points,
    offsets,
    anyWidths ? std::span<const float>(widths) : std::span<const float>(),
    static_cast<float>(width),
    light,
    options);
  this->BuiltFrom = std::move(from);
  this->BuiltWidth = width;
  std::copy(towardsLight, towardsLight + 3, this->BuiltLight);
  this->BuiltSettings = this->GetMTime();
  ++this->Builds;
  return true;
}

void vtkHairSelfShadow::ShadeSkin(vtkPolyData* skin, const double colour[3], double keyShare) const
{
  auto transmittance = vtkSmartPointer<vtkFloatArray>::New();
  this->Transmittances(skin, transmittance);
  const vtkIdType count = skin->GetNumberOfPoints();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("SkinUnderHair");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double lit = 1.0 - keyShare * (1.0 - transmittance->GetValue(i));
    for (int c = 0; c < 3; ++c)
    {
      colours->SetValue(3 * i + c,
        static_cast<unsigned char>(std::lround(255.0 * std::clamp(colour[c] * lit, 0.0, 1.0))));
    }
  }
  skin->GetPointData()->SetScalars(colours);
}

void vtkHairSelfShadow::Transmittances(vtkPolyData* strands, vtkFloatArray* out) const
{
  const vtkIdType count = strands ? strands->GetNumberOfPoints() : 0;
  out->SetNumberOfComponents(1);
  out->SetNumberOfTuples(count);
  if (count == 0)
  {
    return;
  }
  std::span<float> values(out->GetPointer(0), static_cast<std::size_t>(count));
  if (!this->Shadow)
  {
    std::fill(values.begin(), values.end(), 1.0f);
    return;
  }
  std::vector<glm::vec3> copy;
  this->Shadow->transmittances(floatPoints(strands, copy), values);
}
