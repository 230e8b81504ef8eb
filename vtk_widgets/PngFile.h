#pragma once
/**
 * @file PngFile.h
 * @brief Rendered images saved as PNG files.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <string>

class vtkImageData;

namespace follicle
{
/// Writes @p image as an 8-bit PNG through a temporary sibling renamed over @p pngPath
/// (hair/io/AtomicFile.h). @throws hair::Error naming the file when it cannot be written.
VTKHAIRWIDGETS_EXPORT void writePngAtomically(vtkImageData* image, const std::string& pngPath);
} // namespace follicle
