#pragma once
// An exact, order-independent sum of doubles: a fixed-point accumulator wide enough for
// every finite double (bit 0 is 2^-1074, the smallest subnormal), in 32-bit digits held in
// int64 words so that additions need no carries. Summing the same values in any order, or
// split over any number of partial accumulators whose words are added as integers (an
// MPI_SUM over ranks), gives the same words, and round() gives the correctly rounded
// (nearest, ties to even) double of the exact sum. This is how the global energies stay
// bitwise independent of the decomposition without any rank seeing every layer.
#include <array>
#include <bit>
#include <cstdint>
#include <span>

namespace granwave {

class ExactSum {
 public:
  // 2046 possible bit positions of a double's lowest mantissa bit, 53 mantissa bits, and
  // room for 2^64 terms above the largest double: 68 digits of 32 bits.
  static constexpr int kDigits = 68;
  // The digits, then the counts of NaN, +inf and -inf terms (non-finite terms are not
  // added to the digits; they decide the result as IEEE addition would).
  static constexpr int kWords = kDigits + 3;
  static constexpr int kNaNWord = kDigits, kPlusInfWord = kDigits + 1, kMinusInfWord = kDigits + 2;
  static constexpr std::int64_t kNormalizeAfterAdds = std::int64_t{1} << 30;

  void add(double x);
  void clear() { words_.fill(0); }
  // Carries every digit into [0, 2^32) but the top one, which keeps the sign. The value is
  // unchanged; add() calls it before any word could overflow.
  void normalize();
  // The correctly rounded double of the exact sum (inf on overflow, NaN for inf - inf).
  double round() const;

  // The words, for reduction over processes: normalize() first, add the words of every
  // partial sum as integers (at most 2^31 partial sums), then assign them and round().
  std::span<std::int64_t, kWords> words() { return words_; }
  std::span<const std::int64_t, kWords> words() const { return words_; }

 private:
  std::array<std::int64_t, kWords> words_{};
  // Additions since the last normalize(): each changes a word by less than 2^32.
  std::int64_t pending_ = 0;
};

// Inline: the probe adds two terms per particle and sample.
inline void ExactSum::add(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  const bool negative = (bits >> 63) != 0;
  if (biased == 0x7ff) {
    ++words_[fraction != 0 ? kNaNWord : (negative ? kMinusInfWord : kPlusInfWord)];
    return;
  }
  if (biased == 0 && fraction == 0) return;
  // x = mantissa * 2^(lowest - 1074): normal numbers carry the implicit bit.
  const std::uint64_t mantissa = biased ? fraction | (std::uint64_t{1} << 52) : fraction;
  const int lowest = biased ? biased - 1 : 0;
  __extension__ const unsigned __int128 shifted = static_cast<unsigned __int128>(mantissa)
                                                  << (lowest & 31);
  const int digit = lowest >> 5;
  for (int k = 0; k < 3; ++k) {
    const auto part = static_cast<std::int64_t>((shifted >> (32 * k)) & 0xffffffffu);
    words_[digit + k] += negative ? -part : part;
  }
  if (++pending_ >= kNormalizeAfterAdds) normalize();
}

}  // namespace granwave
