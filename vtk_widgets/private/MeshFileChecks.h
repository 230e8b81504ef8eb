#pragma once
/**
 * @file MeshFileChecks.h
 * @brief Checks of PLY and OBJ files before VTK's readers see them. Private to vtkHairWidgets
 * (MeshFiles.cxx runs them).
 *
 * vtkPLYReader 9.1 crashes (segfault or double free) on a header without end_header, a file
 * without a vertex element or a truncated body; vtkOBJReader reads a malformed number as 0
 * without a word, which would silently move a vertex.
 */
#include <string>

namespace follicle
{
/// Walks a whole PLY file (header and body) without keeping anything.
/// @throws hair::Error "<path>: <problem>" for anything vtkPLYReader would crash on.
void checkPly(const std::string& path);

/// Checks the numbers of an OBJ file's v, vt, vn and f lines.
/// @throws hair::Error "<path>: line <n>: malformed '<keyword>' line".
void checkObj(const std::string& path);
} // namespace follicle
