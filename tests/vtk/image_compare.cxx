/**
 * @file image_compare.cxx
 * @brief follicle_image_compare CANDIDATE.png BASELINE.png THRESHOLD [OUTPUT_DIR]
 *
 * Compares a rendered image with its baseline using VTK 9.1's vtkImageDifference, the metric
 * vtkRegressionTestImageThreshold uses: shifts of up to two pixels are allowed and the
 * thresholded error is compared with THRESHOLD (VTK's own tests use 0.15).
 *
 * Exit status: 0 when the error is ≤ THRESHOLD; 1 when it is not, when the sizes differ, or when
 * the baseline is missing; 2 for bad arguments or an unreadable candidate. With a missing
 * baseline the candidate is copied to OUTPUT_DIR/<baseline name>.candidate.png so it can be
 * reviewed and committed; a failed comparison writes OUTPUT_DIR/<baseline name>.diff.png.
 * OUTPUT_DIR defaults to the tests' output folder.
 */
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace
{
constexpr int kPass = 0;
constexpr int kFail = 1;
constexpr int kUsage = 2;

/// Reads an 8-bit PNG as RGB (alpha dropped); nothing on failure, with the reason in @p why.
vtkSmartPointer<vtkImageData> readRgb(const std::string& path, std::string& why)
{
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  if (!reader->CanReadFile(path.c_str()))
  {
    why = "not a readable PNG";
    return nullptr;
  }
  bool failed = false;
  auto onError = vtkSmartPointer<vtkCallbackCommand>::New();
  onError->SetClientData(&failed);
  onError->SetCallback([](vtkObject*, unsigned long, void* clientData, void*)
    { *static_cast<bool*>(clientData) = true; });
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (failed || !image || image->GetNumberOfPoints() == 0)
  {
    why = "cannot decode the PNG";
    return nullptr;
  }
  const int components = image->GetNumberOfScalarComponents();
  if (components != 3 && components != 4)
  {
    why = "has " + std::to_string(components) + " channels, expected RGB or RGBA";
    return nullptr;
  }
  auto rgb = vtkSmartPointer<vtkImageData>::New();
  if (components == 4)
  {
    auto extract = vtkSmartPointer<vtkImageExtractComponents>::New();
    extract->SetInputData(image);
    extract->SetComponents(0, 1, 2);
    extract->Update();
    rgb->DeepCopy(extract->GetOutput());
  }
  else
  {
    rgb->DeepCopy(image);
  }
  return rgb;
}

bool writePng(vtkImageData* image, const std::filesystem::path& path)
{
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputData(image);
  writer->SetFileName(path.string().c_str());
  writer->Write();
  return writer->GetErrorCode() == 0;
}

std::optional<double> parseThreshold(const std::string& text)
{
  try
  {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && value >= 0.0)
    {
      return value;
    }
  }
  catch (const std::exception&)
  {
  }
  return std::nullopt;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4 && argc != 5)
  {
    std::cerr
      << "usage: follicle_image_compare CANDIDATE.png BASELINE.png THRESHOLD [OUTPUT_DIR]\n";
    return kUsage;
  }
  const std::string candidatePath = argv[1];
  const std::filesystem::path baselinePath = argv[2];
  const std::optional<double> threshold = parseThreshold(argv[3]);
  if (!threshold)
  {
    std::cerr << "follicle_image_compare: bad threshold '" << argv[3] << "'\n";
    return kUsage;
  }
#ifdef FOLLICLE_TEST_OUTPUT_DIR
  std::filesystem::path outputDir = argc == 5 ? argv[4] : FOLLICLE_TEST_OUTPUT_DIR;
#else
  std::filesystem::path outputDir =
    argc == 5 ? argv[4] : std::filesystem::path(candidatePath).parent_path();
#endif
  const std::string name = baselinePath.stem().string();

  std::string why;
  vtkSmartPointer<vtkImageData> candidate = readRgb(candidatePath, why);
  if (!candidate)
  {
    std::cerr << candidatePath << ": " << why << "\n";
    return kUsage;
  }

  std::error_code ec;
  if (!std::filesystem::exists(baselinePath, ec))
  {
    const std::filesystem::path copy = outputDir / (name + ".candidate.png");
    std::filesystem::create_directories(outputDir, ec);
    std::filesystem::copy_file(
      candidatePath, copy, std::filesystem::copy_options::overwrite_existing, ec);
    std::cerr << baselinePath.string() << ": no baseline. "
              << (ec ? "Could not save the candidate: " + ec.message()
                     : "The candidate is at " + copy.string() +
                       "; if it is right, copy it to the baseline path.")
              << "\n";
    return kFail;
  }
  vtkSmartPointer<vtkImageData> baseline = readRgb(baselinePath.string(), why);
  if (!baseline)
  {
    std::cerr << baselinePath.string() << ": " << why << "\n";
    return kFail;
  }

  int candidateSize[3];
  int baselineSize[3];
  candidate->GetDimensions(candidateSize);
  baseline->GetDimensions(baselineSize);
  if (candidateSize[0] != baselineSize[0] || candidateSize[1] != baselineSize[1])
  {
    std::cerr << candidatePath << ": size " << candidateSize[0] << "×" << candidateSize[1]
              << " differs from the baseline's " << baselineSize[0] << "×" << baselineSize[1]
              << " (" << baselinePath.string() << ")\n";
    return kFail;
  }

  auto difference = vtkSmartPointer<vtkImageDifference>::New();
  difference->SetInputData(candidate);
  difference->SetImageData(baseline);
  difference->AllowShiftOn();
  difference->Update();
  // With shifts allowed the plain error is not meaningful; VTK's tests use this one.
  const double error = difference->GetThresholdedError();
  std::cout << candidatePath << ": error " << error << " (threshold " << *threshold << ") against "
            << baselinePath.string() << "\n";
  if (error <= *threshold)
  {
    return kPass;
  }
  std::filesystem::create_directories(outputDir, ec);
  const std::filesystem::path diffPath = outputDir / (name + ".diff.png");
  if (writePng(difference->GetOutput(), diffPath))
  {
    std::cerr << "differences written to " << diffPath.string() << "\n";
  }
  return kFail;
}
