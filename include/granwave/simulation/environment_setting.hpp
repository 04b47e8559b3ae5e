#pragma once
// Sizes that tests and benchmarks may set through the environment (docs/user-guide.md,
// "Debugging parallel runs"), such as GRANWAVE_SAMPLE_BATCH_BYTES.

namespace granwave {

// The value of the environment variable `name` if it is a whole number >= 1, else
// `fallback` (unset, empty, or anything else).
long positive_environment_setting(const char* name, long fallback);

}  // namespace granwave
