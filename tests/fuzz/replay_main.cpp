// Replays fuzz inputs through a target's LLVMFuzzerTestOneInput without libFuzzer, so the
// normal build (GCC, no sanitizer runtime needed) runs every seed and every regression input.
//   fuzz_replay_<target> FILE_OR_FOLDER...
// A crash or a violated oracle aborts (the test fails); an empty corpus is an error too.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace
{
void replay(const std::filesystem::path& file, std::size_t& count)
{
  std::ifstream in(file, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail())
  {
    std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
    std::exit(1);
  }
  std::fprintf(stderr, "replay: %s (%zu bytes)\n", file.c_str(), bytes.size());
  // A copy of its own, exactly sized, so ASan sees any read past the input's end.
  std::vector<std::uint8_t> input(bytes.begin(), bytes.end());
  LLVMFuzzerTestOneInput(input.data(), input.size());
  ++count;
}
} // namespace

int main(int argc, char** argv)
{
  std::size_t count = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::filesystem::path path = argv[i];
    if (std::filesystem::is_directory(path))
    {
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::directory_iterator(path))
      {
        if (entry.is_regular_file() && entry.path().filename().string().front() != '.')
        {
          files.push_back(entry.path());
        }
      }
      std::sort(files.begin(), files.end());
      for (const auto& file : files)
      {
        replay(file, count);
      }
    }
    else if (std::filesystem::is_regular_file(path))
    {
      replay(path, count);
    }
    else
    {
      std::fprintf(stderr, "replay: %s does not exist\n", path.c_str());
      return 1;
    }
  }
  if (count == 0)
  {
    std::fprintf(stderr, "replay: no inputs\n");
    return 1;
  }
  std::printf("replayed %zu inputs\n", count);
  return 0;
}
