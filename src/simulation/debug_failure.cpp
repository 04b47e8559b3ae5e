#include "granwave/simulation/debug_failure.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace granwave {

DebugFailure::DebugFailure(int rank) {
  const char* text = std::getenv("GRANWAVE_DEBUG_FAIL");
  if (text == nullptr) return;
  int on_rank = -1, consumed = 0;
  long step = -1;
  if (std::sscanf(text, "%d:%ld%n", &on_rank, &step, &consumed) < 2 || on_rank != rank) return;
  step_ = step;
  input_error_ = std::strcmp(text + consumed, ":input") == 0;
}

void DebugFailure::at_step(long step, const Input& input) const {
  if (step != step_) return;
  const std::string what = "GRANWAVE_DEBUG_FAIL: failing at step " + std::to_string(step);
  if (input_error_) throw input.error("run.duration", what);
  throw std::runtime_error(what);
}

}  // namespace granwave
