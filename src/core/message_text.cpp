#include "granwave/core/message_text.hpp"

#include <cmath>
#include <cstdio>

namespace granwave {

std::string count_text(long long n, const std::string& singular, const std::string& plural) {
  const std::string& word = n == 1 ? singular : (plural.empty() ? singular + "s" : plural);
  return std::to_string(n) + " " + word;
}

std::string duration_text(double seconds) {
  char text[64];
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "?";
  if (seconds < 60.0) {
    std::snprintf(text, sizeof text, seconds < 10.0 ? "%.1f s" : "%.0f s", seconds);
    return text;
  }
  const long long whole = std::llround(seconds);
  if (whole < 3600) {
    std::snprintf(text, sizeof text, "%lld min %02lld s", whole / 60, whole % 60);
  } else {
    std::snprintf(text, sizeof text, "%lld h %02lld min", whole / 3600, (whole % 3600) / 60);
  }
  return text;
}

}  // namespace granwave
