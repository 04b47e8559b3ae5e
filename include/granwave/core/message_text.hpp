#pragma once
// Small pieces of human-readable messages, the same in every progress line and summary.
#include <string>

namespace granwave {

// "1 realization", "3 realizations"; `plural` defaults to `singular` + "s".
std::string count_text(long long n, const std::string& singular, const std::string& plural = "");

// A duration the way a person reads it: "0.4 s", "12.1 s", "2 min 40 s", "3 h 05 min".
std::string duration_text(double seconds);

}  // namespace granwave
