#pragma once
/**
 * @class vtkHairVolumeReader
 * @brief Reads a scalar volume Follicle extracts isosurfaces from.
 *
 * vtkHairVolumeReader is a source object that reads FileName, choosing the reader by its
 * extension (case-insensitive):
 * - .vti: vtkXMLImageDataReader, and .mha / .mhd: vtkMetaImageReader → vtkImageData;
 * - .vts: vtkXMLStructuredGridReader → vtkStructuredGrid.
 * The output is the data set as the file holds it (GetOutput() is a vtkDataSet of the type the
 * extension names); follicle::toVolume turns it into a hair::Volume, and
 * follicle::readVolumeFile does both.
 *
 * Any error event of the reader used counts as a failure, and so does a file without points.
 * On failure the output is empty, the reader reports a VTK error and GetErrorMessage() holds one
 * line naming the file and the problem: "<file>: <problem>".
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkDataSetAlgorithm.h>
#include <vtkSmartPointer.h> // for Reader

#include <memory>
#include <string>

namespace follicle
{
class VtkErrorCollector;
}

class VTKHAIRWIDGETS_EXPORT vtkHairVolumeReader : public vtkDataSetAlgorithm
{
public:
  static vtkHairVolumeReader* New();
  // clang-format off
  vtkTypeMacro(vtkHairVolumeReader, vtkDataSetAlgorithm)
    // clang-format on
    void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * 1 if @p fileName is a regular file whose extension names a format this reader reads and
   * whose header the VTK reader for it accepts, else 0. The file is not read through.
   */
  static int CanReadFile(const char* fileName);

  /// The last failure as "<file>: <problem>"; empty after a successful read.
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkHairVolumeReader();
  ~vtkHairVolumeReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestInformation(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkHairVolumeReader(const vtkHairVolumeReader&) = delete;
  void operator=(const vtkHairVolumeReader&) = delete;

  /// Records @p message (a whole "<file>: <problem>" line), reports it, returns 0.
  int Fail(const std::string& message);

  char* FileName = nullptr;
  std::string ErrorMessage;
  // The VTK reader for the current file, set up by RequestInformation, and what it reported
  // (declared first: the reader, which calls it, goes first).
  std::unique_ptr<follicle::VtkErrorCollector> ReaderErrors;
  vtkSmartPointer<vtkAlgorithm> Reader;
};
