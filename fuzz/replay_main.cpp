// Replays fuzz inputs without libFuzzer: `TARGET_replay PATH...` feeds every file under each
// PATH (directories recursively, in sorted order) to LLVMFuzzerTestOneInput once. Built with
// any compiler, so ctest runs the committed corpora and regressions on every build; a violated
// invariant aborts with the file name printed just before. With FLOWCERT_REPLAY_TIMES set it
// prints "milliseconds path" per input (fuzz/trim_corpus uses it). At the end it prints the mean time
// and median per input and the slowest inputs (the work per input bounds a campaign's executions/s).
#include "fuzz/fuzz_check.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const fs::path root(argv[i]);
    if (fs::is_directory(root)) {
      for (const auto& entry : fs::recursive_directory_iterator(root))
        if (entry.is_regular_file()) files.push_back(entry.path());
    } else if (fs::is_regular_file(root)) {
      files.push_back(root);
    } else {
      std::cerr << "replay: no such file or directory: " << root << "\n";
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<std::pair<double, std::string>> seconds;  // per input
  const bool per_input = std::getenv("FLOWCERT_REPLAY_TIMES") != nullptr;
  double total = 0;
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::cerr << "replay: " << file.string() << "\n";
    const auto start = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    seconds.emplace_back(s, file.string());
    if (per_input) std::cout << 1e3 * s << " " << file.string() << "\n";
    total += s;
  }
  std::cout << "replayed " << files.size() << " inputs";
  if (!files.empty()) {
    std::sort(seconds.rbegin(), seconds.rend());
    std::cout << " in " << total << " s (mean " << 1e3 * total / static_cast<double>(files.size()) << " ms, median "
              << 1e3 * seconds[seconds.size() / 2].first << " ms); slowest:";
    for (std::size_t i = 0; i < seconds.size() && i < 3; ++i)
      std::cout << " " << fs::path(seconds[i].second).filename().string() << " " << 1e3 * seconds[i].first << " ms";
  }
  std::cout << "\n";
  return files.empty() ? 1 : 0;
}
