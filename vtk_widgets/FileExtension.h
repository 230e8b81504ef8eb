#pragma once
/**
 * @file FileExtension.h
 * @brief The extension that picks a file's reader or writer.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <string>

namespace follicle
{
/// The extension of @p path in lower case, with its dot (".vtp"), or empty.
VTKHAIRWIDGETS_EXPORT std::string lowerExtension(const std::string& path);
} // namespace follicle
