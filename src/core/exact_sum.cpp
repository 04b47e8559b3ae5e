#include "granwave/core/exact_sum.hpp"

#include <bit>
#include <cmath>
#include <limits>

namespace granwave {

namespace {
constexpr int kNaN = ExactSum::kNaNWord, kPlusInf = ExactSum::kPlusInfWord,
              kMinusInf = ExactSum::kMinusInfWord;
__extension__ typedef unsigned __int128 u128;  // a GCC and Clang extension
}  // namespace

void ExactSum::normalize() {
  for (int k = 0; k + 1 < kDigits; ++k) {
    const std::int64_t carry = words_[k] >> 32;  // floor division by 2^32
    words_[k] -= carry * (std::int64_t{1} << 32);
    words_[k + 1] += carry;
  }
  pending_ = 0;
}

double ExactSum::round() const {
  if (words_[kNaN] > 0 || (words_[kPlusInf] > 0 && words_[kMinusInf] > 0))
    return std::numeric_limits<double>::quiet_NaN();
  if (words_[kPlusInf] > 0) return std::numeric_limits<double>::infinity();
  if (words_[kMinusInf] > 0) return -std::numeric_limits<double>::infinity();

  ExactSum magnitude = *this;
  magnitude.normalize();
  std::array<std::int64_t, kWords>& d = magnitude.words_;
  const bool negative = d[kDigits - 1] < 0;
  if (negative) {
    for (int k = 0; k < kDigits; ++k) d[k] = -d[k];
    magnitude.normalize();
  }
  int top = kDigits - 1;
  while (top >= 0 && d[top] == 0) --top;
  if (top < 0) return 0.0;
  // Beyond 2^32 in the top word the value is far above the largest double.
  if (d[top] >= (std::int64_t{1} << 32)) return negative ? -HUGE_VAL : HUGE_VAL;

  // The four highest digits as one 128-bit window worth window * 2^(32 (top - 3) - 1074);
  // whatever lies below only matters as a sticky bit for rounding.
  u128 window = 0;
  for (int k = top; k > top - 4; --k)
    window = (window << 32) | static_cast<std::uint64_t>(k >= 0 ? d[k] : 0);
  bool sticky = false;
  for (int k = top - 4; k >= 0; --k) sticky = sticky || d[k] != 0;
  const int window_exponent = 32 * (top - 3) - 1074;
  const auto high = static_cast<std::uint64_t>(window >> 64);
  const int top_bit = high ? 127 - std::countl_zero(high)
                           : 63 - std::countl_zero(static_cast<std::uint64_t>(window));
  double result = 0.0;
  if (top_bit < 53) {
    // Fewer than 54 significant bits, none below the window: exact (subnormals included).
    result = std::ldexp(static_cast<double>(static_cast<std::uint64_t>(window)), window_exponent);
  } else {
    const int shift = top_bit - 52;
    std::uint64_t mantissa = static_cast<std::uint64_t>(window >> shift);
    const u128 rest = window & ((u128{1} << shift) - 1);
    const u128 half = u128{1} << (shift - 1);
    const bool up = rest > half || (rest == half && (sticky || (mantissa & 1)));
    mantissa += up ? 1 : 0;  // 2^53 is still exact
    result = std::ldexp(static_cast<double>(mantissa), window_exponent + shift);
  }
  return negative ? -result : result;
}

}  // namespace granwave
