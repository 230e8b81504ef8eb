#pragma once
/**
 * @class vtkHairMeshReader
 * @brief Reads a surface mesh file of any format Follicle accepts into polygons.
 *
 * vtkHairMeshReader is a source object that reads FileName, choosing the format by its
 * extension (case-insensitive):
 * - .obj: vtkOBJReader (keeps texture coordinates and normals),
 * - .ply: vtkPLYReader,
 * - .stl: vtkSTLReader (duplicate points merged),
 * - .vtp: vtkXMLPolyDataReader,
 * - .off: hair::readOff (VTK 9.1 has no OFF reader).
 *
 * The output holds the mesh's points (float) and its polygons, triangle strips split into
 * triangles (keeping their orientation; degenerate strip triangles dropped), vertices and lines
 * left out, with the active point normals ("Normals") and texture coordinates ("UV") where the
 * file has them. Its positions are finite and every polygon's point ids are valid.
 *
 * VTK readers report trouble through error events and often carry on with partial output, so
 * any error event of the reader used, or of its executive, counts as a failure, and so does a
 * result without points or polygons. VTK 9.1's PLY reader crashes on truncated files and its
 * OBJ reader reads bad numbers as 0, so PLY and OBJ files are checked first. On failure the
 * output is empty, the reader reports a VTK error and GetErrorMessage() holds one line naming
 * the file and the problem: "<file>: <problem>" (follicle::readMeshFile throws it as a
 * hair::Error).
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkPolyDataAlgorithm.h>

#include <string>

class VTKHAIRWIDGETS_EXPORT vtkHairMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkHairMeshReader* New();
  // clang-format off
  vtkTypeMacro(vtkHairMeshReader, vtkPolyDataAlgorithm)
    // clang-format on
    void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * 1 if @p fileName is a regular file whose extension names a format this reader reads (and,
   * for .ply and .vtp, whose first bytes say so), else 0. The file is not read through.
   */
  static int CanReadFile(const char* fileName);

  /// The last failure as "<file>: <problem>"; empty after a successful read.
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkHairMeshReader();
  ~vtkHairMeshReader() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkHairMeshReader(const vtkHairMeshReader&) = delete;
  void operator=(const vtkHairMeshReader&) = delete;

  char* FileName = nullptr;
  std::string ErrorMessage;
};
