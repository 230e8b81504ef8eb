#include "vtkHairVolumeReader.h"

#include "FileExtension.h"
#include "VtkErrorCollector.h"

#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationDoubleVectorKey.h>
#include <vtkInformationIntegerVectorKey.h>
#include <vtkInformationVector.h>
#include <vtkMetaImageReader.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLStructuredGridReader.h>

#include <filesystem>
#include <system_error>

vtkStandardNewMacro(vtkHairVolumeReader);

vtkHairVolumeReader::vtkHairVolumeReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkHairVolumeReader::~vtkHairVolumeReader()
{
  this->SetFileName(nullptr);
}

int vtkHairVolumeReader::CanReadFile(const char* fileName)
{
  std::error_code ec;
  if (fileName == nullptr || !std::filesystem::is_regular_file(fileName, ec))
  {
    return 0;
  }
  const std::string extension = follicle::lowerExtension(fileName);
  if (extension == ".vti")
  {
    vtkNew<vtkXMLImageDataReader> xml;
    return xml->CanReadFile(fileName) != 0 ? 1 : 0;
  }
  if (extension == ".mha" || extension == ".mhd")
  {
    vtkNew<vtkMetaImageReader> meta;
    return meta->CanReadFile(fileName) != 0 ? 1 : 0;
  }
  if (extension == ".vts")
  {
    vtkNew<vtkXMLStructuredGridReader> xml;
    return xml->CanReadFile(fileName) != 0 ? 1 : 0;
  }
  return 0;
}

int vtkHairVolumeReader::FillOutputPortInformation(int /*port*/, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataSet");
  return 1;
}

int vtkHairVolumeReader::RequestDataObject(vtkInformation* /*request*/,
  vtkInformationVector** /*inputVector*/,
  vtkInformationVector* outputVector)
{
  // The extension names the output's type: a structured grid for .vts, else image data.
  const bool structured =
    this->FileName != nullptr && follicle::lowerExtension(this->FileName) == ".vts";
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* current = vtkDataObject::GetData(outInfo);
  if (current == nullptr || !current->IsA(structured ? "vtkStructuredGrid" : "vtkImageData"))
  {
    vtkSmartPointer<vtkDataSet> output;
    if (structured)
    {
      output = vtkSmartPointer<vtkStructuredGrid>::New();
    }
    else
    {
      output = vtkSmartPointer<vtkImageData>::New();
    }
    outInfo->Set(vtkDataObject::DATA_OBJECT(), output);
  }
  return 1;
}

int vtkHairVolumeReader::RequestInformation(vtkInformation* /*request*/,
  vtkInformationVector** /*inputVector*/,
  vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->Reader = nullptr;
  this->ReaderErrors.reset();
  if (this->FileName == nullptr)
  {
    return this->Fail("no volume file name given");
  }
  const std::string path = this->FileName;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
  {
    return this->Fail(path + ": no such file");
  }
  const std::string extension = follicle::lowerExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".vti")
  {
    auto xml = vtkSmartPointer<vtkXMLImageDataReader>::New();
    xml->SetFileName(path.c_str());
    reader = xml;
  }
  else if (extension == ".mha" || extension == ".mhd")
  {
    auto meta = vtkSmartPointer<vtkMetaImageReader>::New();
    meta->SetFileName(path.c_str());
    if (meta->CanReadFile(path.c_str()) == 0)
    {
      return this->Fail(path + ": not a MetaImage file");
    }
    reader = meta;
  }
  else if (extension == ".vts")
  {
    auto xml = vtkSmartPointer<vtkXMLStructuredGridReader>::New();
    xml->SetFileName(path.c_str());
    reader = xml;
  }
  else
  {
    return this->Fail(path + ": unknown volume format '" + extension +
      "' (Follicle reads .vti, .mha, .mhd and .vts)");
  }
  this->ReaderErrors = std::make_unique<follicle::VtkErrorCollector>();
  this->ReaderErrors->observe(reader);
  // The executive reports "Algorithm ... returned failure" on itself, not on the reader.
  this->ReaderErrors->observe(reader->GetExecutive());
  reader->UpdateInformation();
  if (this->ReaderErrors->failed())
  {
    return this->Fail(path + ": cannot read: " + this->ReaderErrors->message());
  }
  // What the pipeline needs to know of the data before it is read: its extent and placement.
  vtkInformation* from = reader->GetOutputInformation(0);
  vtkInformation* to = outputVector->GetInformationObject(0);
  if (from->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    to->CopyEntry(from, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  }
  for (vtkInformationDoubleVectorKey* key :
    { vtkDataObject::ORIGIN(), vtkDataObject::SPACING(), vtkDataObject::DIRECTION() })
  {
    if (from->Has(key))
    {
      to->CopyEntry(from, key);
    }
  }
  this->Reader = reader;
  return 1;
}

int vtkHairVolumeReader::RequestData(vtkInformation* /*request*/,
  vtkInformationVector** /*inputVector*/,
  vtkInformationVector* outputVector)
{
  if (this->Reader == nullptr)
  {
    return this->Fail(this->ErrorMessage.empty() ? "no volume read" : this->ErrorMessage);
  }
  const std::string path = this->FileName;
  this->Reader->Update();
  if (this->ReaderErrors->failed())
  {
    return this->Fail(path + ": cannot read: " + this->ReaderErrors->message());
  }
  vtkDataSet* data = vtkDataSet::SafeDownCast(this->Reader->GetOutputDataObject(0));
  if (data == nullptr || data->GetNumberOfPoints() == 0)
  {
    return this->Fail(path + ": the file holds no points");
  }
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  output->ShallowCopy(data);
  return 1;
}

int vtkHairVolumeReader::Fail(const std::string& message)
{
  this->ErrorMessage = message;
  vtkErrorMacro(<< message);
  return 0;
}

void vtkHairVolumeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName != nullptr ? this->FileName : "(none)") << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
