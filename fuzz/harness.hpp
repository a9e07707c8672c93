#pragma once
// Shared by the libFuzzer harnesses (README "Fuzzing and sanitizers"): what counts as a finding.
//
// A bad input must end in symdyn::InputError (the CLI's exit 2). Any other exception would be
// the CLI's "internal error" (exit 1), which issue 14 forbids for any input file: the harness
// aborts on it, so that libFuzzer records the input as a crash. Crashes, hangs (-timeout),
// leaks and sanitizer reports are findings by themselves.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "symdyn/error.hpp"

// The sanitizers' defaults (CLN's one static leak suppressed) come from
// cmake/sanitizer_defaults.cpp, linked into every harness.

namespace symdyn_fuzz {

template <class F>
void run_expecting_input_errors_only(const char* stage, F&& f) {
  try {
    f();
  } catch (const symdyn::InputError& e) {
    // The CLI prints this; make sure formatting it is safe too.
    const std::string text = e.formatted();
    if (text.find('\n') != std::string::npos) {
      std::fprintf(stderr, "fuzz: %s: an error message spans lines: %s\n", stage, text.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: %s: internal error (not an InputError): %s\n", stage, e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: %s: unknown exception\n", stage);
    std::abort();
  }
}

}  // namespace symdyn_fuzz
