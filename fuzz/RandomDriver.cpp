// A stand-in for libFuzzer where clang is not at hand: feeds a fuzz target's
// LLVMFuzzerTestOneInput with random byte strings (no coverage guidance) for a
// number of runs or seconds, then with each file named on the command line.
//
//   penumbra_fuzz_geometry_random [--runs N] [--seconds S] [--seed K] [--max-len L] [FILE...]

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  long runs = -1;
  double seconds = 60.0;
  unsigned seed = 1;
  std::size_t maxLength = 64;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::atol(argv[++i]);
    else if (a == "--seconds" && i + 1 < argc) seconds = std::atof(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    else if (a == "--max-len" && i + 1 < argc) maxLength = static_cast<std::size_t>(std::atol(argv[++i]));
    else files.push_back(a);
  }
  for (const std::string& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::mt19937 random(seed);
  const auto start = std::chrono::steady_clock::now();
  long done = 0;
  std::vector<std::uint8_t> input;
  while (runs < 0 ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds
                  : done < runs) {
    input.resize(2 + random() % (maxLength - 1));
    for (std::uint8_t& b : input) b = static_cast<std::uint8_t>(random());
    // Keep the input that is about to run, so that a crash leaves it behind.
    {
      std::ofstream last("penumbra-fuzz-last-input", std::ios::binary | std::ios::trunc);
      last.write(reinterpret_cast<const char*>(input.data()), static_cast<std::streamsize>(input.size()));
    }
    LLVMFuzzerTestOneInput(input.data(), input.size());
    ++done;
    if (done % 100 == 0) {
      std::printf("%ld runs, %.0f s\n", done,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      std::fflush(stdout);
    }
  }
  std::printf("done: %ld runs (seed %u) in %.0f s, no failure\n", done, seed,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}
