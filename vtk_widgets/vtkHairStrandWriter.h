#pragma once
/**
 * @class vtkHairStrandWriter
 * @brief Writes strands (vtkHairStrandSource's polylines) as a binary VTK XML PolyData `.vtp`
 * file, atomically.
 *
 * vtkHairStrandWriter is a sink: give it vtkHairStrandSource's output (with StrandAttributes on,
 * the file keeps every strand's length, texel and exact colour, and follicle::readStrandsVtp
 * reads the groom back) and call Write(). The file is written to a temporary sibling, flushed,
 * and renamed over FileName (hair/io/AtomicFile.h): a reader never sees half a file and a failed
 * write leaves FileName as it was.
 *
 * On failure Write() returns 0, the writer reports a VTK error and GetErrorMessage() holds one
 * line naming the file and the problem: "<file>: <problem>" (follicle::writeStrandsVtp throws
 * it as a hair::Error).
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkWriter.h>

#include <string>

class vtkPolyData;

class VTKHAIRWIDGETS_EXPORT vtkHairStrandWriter : public vtkWriter
{
public:
  static vtkHairStrandWriter* New();
  // clang-format off
  vtkTypeMacro(vtkHairStrandWriter, vtkWriter)
    // clang-format on
    void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write (its extension is not checked: `.vtp` is the convention).
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /// The input, as poly data.
  vtkPolyData* GetInput();

  /// The last failure as "<file>: <problem>"; empty after a successful write.
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkHairStrandWriter();
  ~vtkHairStrandWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

private:
  vtkHairStrandWriter(const vtkHairStrandWriter&) = delete;
  void operator=(const vtkHairStrandWriter&) = delete;

  void Fail(const std::string& message);

  char* FileName = nullptr;
  std::string ErrorMessage;
};
