#pragma once
/**
 * @file StyleParameters.h
 * @brief A style's parameters without its maps and single strands — what the app's Style panel
 * edits and its undo records — and how much of a session a change of them regrows.
 */
#include "hair/style/Style.h"

#include <string>
#include <vector>

namespace follicle
{
/// Every parameter of doc/STYLE_FORMAT.md that is not a map or a single strand.
struct StyleParameters
{
  hair::GrowthParameters growth;
  hair::MappingParameters mapping;
  hair::VolumeParameters volume;
  hair::SurfaceCollisionParameters collision;
  hair::AppearanceParameters appearance;
  hair::ExportParameters exports; ///< how strand files are written (regrows nothing)
};

/// What a parameter change needs, from least to most.
enum class ParameterScope
{
  Unchanged,  ///< nothing changed
  Appearance, ///< only how the strands are drawn (or written: the export settings)
  Growth,     ///< every tile regrows on the same grower
  Grower      ///< a new grower (mapping, bounding volume, surface collision): regrown from scratch
};

StyleParameters parametersOf(const hair::Style& style);
/// Writes @p parameters into @p style (maps and strands untouched).
void setParametersOf(hair::Style& style, const StyleParameters& parameters);
/// The least a change from @p before to @p after needs (exact comparison of every field).
ParameterScope scopeOf(const StyleParameters& before, const StyleParameters& after);
/// The fields that differ, by their doc/STYLE_FORMAT.md names ("growth.max_length").
std::vector<std::string> changedFields(const StyleParameters& before, const StyleParameters& after);
} // namespace follicle
