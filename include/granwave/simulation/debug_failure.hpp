#pragma once
// GRANWAVE_DEBUG_FAIL=RANK:STEP[:input], for tests of a failure met by one rank only while
// the others carry on into the next collective: rank RANK throws when the wave run reaches
// step STEP (std::runtime_error, or with `:input` an InputError, as a bad value found late
// would be). Unset: nothing happens.
#include "granwave/config/input.hpp"

namespace granwave {

class DebugFailure {
 public:
  explicit DebugFailure(int rank);  // reads the environment
  void at_step(long step, const Input& input) const;

 private:
  long step_ = -1;  // -1: never
  bool input_error_ = false;
};

}  // namespace granwave
