#include "vtkHairStrandWriter.h"

#include "VtkErrorCollector.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"

#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <system_error>

vtkStandardNewMacro(vtkHairStrandWriter);

vtkHairStrandWriter::vtkHairStrandWriter() = default;

vtkHairStrandWriter::~vtkHairStrandWriter()
{
  this->SetFileName(nullptr);
}

vtkPolyData* vtkHairStrandWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkHairStrandWriter::FillInputPortInformation(int /*port*/, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkHairStrandWriter::WriteData()
{
  this->ErrorMessage.clear();
  if (this->FileName == nullptr)
  {
    this->Fail("no strand file name given");
    return;
  }
  const std::string path = this->FileName;
  vtkPolyData* input = this->GetInput();
  if (input == nullptr)
  {
    this->Fail(path + ": no strands to write");
    return;
  }
  try
  {
    const std::filesystem::path temporary = hair::temporarySiblingPath(path);
    vtkNew<vtkXMLPolyDataWriter> writer;
    follicle::VtkErrorCollector errors;
    errors.observe(writer);
    // The executive reports "Algorithm ... returned failure" on itself, not on the writer.
    errors.observe(writer->GetExecutive());
    writer->SetFileName(temporary.string().c_str());
    writer->SetInputData(input);
    writer->SetDataModeToBinary();
    if (writer->Write() == 0 || errors.failed())
    {
      std::error_code ec;
      std::filesystem::remove(temporary, ec);
      this->Fail(path + ": cannot write the strands");
      return;
    }
    hair::replaceWithTemporary(temporary, path);
  }
  catch (const hair::Error& error)
  {
    this->Fail(error.what());
  }
}

void vtkHairStrandWriter::Fail(const std::string& message)
{
  this->ErrorMessage = message;
  this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  vtkErrorMacro(<< message);
}

void vtkHairStrandWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName != nullptr ? this->FileName : "(none)") << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
