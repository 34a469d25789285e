// Invariant checks for the fuzz targets: a violated invariant prints what failed and aborts,
// so libFuzzer (and the corpus replay under ctest) reports it as a crash with the input saved.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

/// libFuzzer entry point; each fuzz/*.cpp target defines it (replay_main.cpp drives it too).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace flowcert::fuzz {

[[noreturn]] inline void invariant_failed(const char* condition, const char* what, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: fuzz invariant violated: %s\n  (%s)\n", file, line, what, condition);
  std::fflush(stderr);
  std::abort();
}

}  // namespace flowcert::fuzz

/// Always on (not `assert`: the targets must check under NDEBUG too).
#define FUZZ_CHECK(condition, what) \
  ((condition) ? (void)0 : ::flowcert::fuzz::invariant_failed(#condition, what, __FILE__, __LINE__))
