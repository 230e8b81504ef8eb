// Runs the follicle_image_compare program the image tests use, to prove it passes equal images
// and fails different ones. No rendering: the images are made here.
#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace
{
std::filesystem::path outputPath(const std::string& name)
{
  const std::filesystem::path dir =
    std::filesystem::path(FOLLICLE_TEST_OUTPUT_DIR) / "image_compare";
  std::filesystem::create_directories(dir);
  return dir / name;
}

/// A @p width × @p height RGB image: a grey gradient with a @p square-pixel white square.
std::filesystem::path writeImage(const std::string& name, int width, int height, int square)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      const bool inSquare = x >= 10 && x < 10 + square && y >= 10 && y < 10 + square;
      const auto grey = static_cast<unsigned char>(inSquare ? 255 : (x * 2) % 200);
      p[0] = p[1] = p[2] = grey;
    }
  }
  const std::filesystem::path path = outputPath(name);
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputData(image);
  writer->SetFileName(path.string().c_str());
  writer->Write();
  return path;
}

int compare(const std::filesystem::path& candidate,
  const std::filesystem::path& baseline,
  const std::string& threshold = "0.15")
{
  const std::string command = std::string("\"") + FOLLICLE_IMAGE_COMPARE + "\" \"" +
    candidate.string() + "\" \"" + baseline.string() + "\" " + threshold + " \"" +
    outputPath("").string() + "\"";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
} // namespace

TEST(VtkImageCompare, EqualImagesPass)
{
  const auto a = writeImage("equal_a.png", 64, 48, 20);
  const auto b = writeImage("equal_b.png", 64, 48, 20);
  EXPECT_EQ(compare(a, b), 0);
  EXPECT_EQ(compare(a, b, "0"), 0);
}

TEST(VtkImageCompare, DifferentImagesFail)
{
  const auto a = writeImage("different_a.png", 64, 48, 0);
  const auto b = writeImage("different_b.png", 64, 48, 30);
  EXPECT_EQ(compare(a, b), 1);
  EXPECT_TRUE(std::filesystem::exists(outputPath("different_b.diff.png")));
}

TEST(VtkImageCompare, SizeMismatchFails)
{
  const auto a = writeImage("size_a.png", 64, 48, 20);
  const auto b = writeImage("size_b.png", 48, 64, 20);
  EXPECT_EQ(compare(a, b), 1);
}

TEST(VtkImageCompare, MissingBaselineFailsAndKeepsTheCandidate)
{
  const auto a = writeImage("missing_a.png", 32, 32, 5);
  const std::filesystem::path candidateCopy = outputPath("missing_baseline.candidate.png");
  std::filesystem::remove(candidateCopy);
  EXPECT_EQ(compare(a, outputPath("missing_baseline.png")), 1);
  EXPECT_TRUE(std::filesystem::exists(candidateCopy));
}

TEST(VtkImageCompare, BadArgumentsAreReported)
{
  const auto a = writeImage("args_a.png", 16, 16, 5);
  EXPECT_EQ(compare(a, a, "lots"), 2);
  EXPECT_EQ(compare(outputPath("no_candidate.png"), a), 2);
}
