#include "granwave/domain/debug_jitter.hpp"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>

namespace granwave {

namespace {

long jitter_microseconds() {
  const char* text = std::getenv("GRANWAVE_DEBUG_JITTER");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (end == text) return kDefaultJitterMicroseconds;  // a word: on
  if (value <= 0) return 0;
  return value == 1 ? kDefaultJitterMicroseconds : value;
}

// Seeded by the launcher's rank (this layer does not call MPI), so that ranks sleep
// differently from one another but alike from one run to the next.
std::uint64_t rank_seed() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (const char* rank = std::getenv(name))
      return 0x9E3779B97F4A7C15ULL * (std::strtoull(rank, nullptr, 10) + 1);
  return 0x2545F4914F6CDD1DULL;
}

struct Jitter {
  long max_us = jitter_microseconds();
  std::mt19937_64 random{rank_seed()};
};

}  // namespace

void debug_jitter() {
  static Jitter jitter;  // the environment is read once
  if (jitter.max_us <= 0) return;
  const std::uint64_t draw = jitter.random();
  if (draw % 4 != 0) return;
  const long us = static_cast<long>((draw >> 8) % static_cast<std::uint64_t>(jitter.max_us + 1));
  std::this_thread::sleep_for(std::chrono::microseconds(us));
}

}  // namespace granwave
