#pragma once
/**
 * @file MeshIO.h
 * @brief Reading OFF polygon soups and writing prepared meshes as OBJ or OFF.
 */
#include "hair/surface/PolygonSoup.h"
#include "hair/surface/TriangleMesh.h"

#include <filesystem>
#include <string>

namespace hair
{
/**
 * @brief Reads an ASCII OFF file ([ST][C][N]OFF headers; '#' comments) into a polygon soup.
 *
 * Output: positions #V, polygons #F (each ≥ 3 indices, not checked against #V here: prepareMesh
 * does that), normals #V for NOFF, uvs #V for STOFF; per-vertex and per-face colours are
 * skipped. source is the file name.
 * Throws hair::Error "<file>: line N: <problem>" for a bad header, absurd or inconsistent counts
 * (checked before allocating), a truncated file, a malformed or non-finite number, a negative
 * index, or data after the last face.
 */
PolygonSoup readOff(const std::filesystem::path& file);

/**
 * @brief Writes @p mesh as Wavefront OBJ: v, then vt and vn when present, and f.
 *
 * The file is replaced atomically (written beside it, then renamed), so a failed write never
 * leaves half a mesh. Throws hair::Error naming the file when it cannot be written.
 */
void writeObj(const TriangleMesh& mesh, const std::filesystem::path& file);

/// @p mesh as ASCII OFF: positions and triangles, and per-vertex uvs (STOFF) when it has them;
/// floats in their shortest form that reads back to the same float.
std::string offText(const TriangleMesh& mesh);

/// Writes offText(@p mesh) atomically like writeObj.
void writeOff(const TriangleMesh& mesh, const std::filesystem::path& file);
} // namespace hair
