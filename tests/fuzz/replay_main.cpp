// Runs a fuzz target's LLVMFuzzerTestOneInput on files, without libFuzzer: the
// seed corpus and every regression input, in the ordinary builds (release,
// ASan+UBSan) as a ctest test. A crash, a sanitizer report or a failed check
// in the target fails the test; each argument is a file or a folder of them.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

namespace {

int run_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read %s\n", path.c_str());
    return 1;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  std::vector<std::uint8_t> data(bytes.begin(),
                                 bytes.end());  // exactly its size: ASan sees overreads
  LLVMFuzzerTestOneInput(data.data(), data.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (LLVMFuzzerInitialize)
    LLVMFuzzerInitialize(&argc, &argv);
  int inputs = 0, errors = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path arg(argv[i]);
    if (std::filesystem::is_directory(arg)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(arg))
        if (e.is_regular_file() && e.path().filename() != ".gitkeep")
          files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        errors += run_file(f);
        ++inputs;
      }
    } else {
      errors += run_file(arg);
      ++inputs;
    }
  }
  std::printf("replay: %d input(s) run, %d unreadable\n", inputs, errors);
  return errors == 0 && inputs > 0 ? 0 : 1;
}
