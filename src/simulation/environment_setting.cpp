#include "granwave/simulation/environment_setting.hpp"

#include <cstdlib>

namespace granwave {

long positive_environment_setting(const char* name, long fallback) {
  const char* text = std::getenv(name);
  if (!text) return fallback;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && value >= 1 ? value : fallback;
}

}  // namespace granwave
