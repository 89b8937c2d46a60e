// Runs a libFuzzer target once over every file of its seed corpus, without
// libFuzzer: GCC has none, and the sanitized build that CI runs is GCC's. A
// target that dies on one of its own seeds (abort, a sanitizer's report, an
// exception escaping) fails the test that runs this, naming the file.
//
//   replay_fuzz_fll .fll DIR_OR_FILE...   every *.fll file under each folder, and each file named

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s EXTENSION DIR_OR_FILE...\n", argv[0]);
    return 2;
  }
  const std::string_view extension = argv[1];
  std::vector<fs::path> seeds;
  for (int i = 2; i < argc; ++i) {
    const fs::path place(argv[i]);
    if (fs::is_regular_file(place)) seeds.push_back(place);
    if (!fs::is_directory(place)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(place))
      if (entry.is_regular_file() && entry.path().extension() == extension) seeds.push_back(entry.path());
  }
  std::sort(seeds.begin(), seeds.end());
  for (const fs::path& seed : seeds) {
    std::fprintf(stderr, "%s\n", seed.c_str());  // the last name printed is the seed that killed it
    std::ifstream in(seed, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replayed %zu %s seeds\n", seeds.size(), argv[1]);
  return seeds.empty() ? 1 : 0;
}
