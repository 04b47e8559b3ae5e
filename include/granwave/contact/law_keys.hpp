#pragma once
// The input keys of contact-law parts (contact.kn, contact.mu_s, ...) and the values a run
// gives them. A part declares its keys next to its arithmetic; the registry (laws.hpp)
// collects them, the config layer reads and checks them, and the part's factory takes its
// values from LawParameters. Nothing here knows about files or TOML.
#include <cstddef>
#include <string_view>
#include <vector>

namespace granwave {

// What a key's value must satisfy. The bound is a number, or the value of another key of
// the contact table (`other`), as in k2 > k1 or mu_s >= mu_d.
struct KeyRule {
  enum class Kind { greater, at_least, inside };  // > bound, >= bound, in (low, high)
  Kind kind = Kind::at_least;
  double low = 0.0;
  double high = 0.0;
  std::string_view other;  // compare with this key's value instead of `low`
  std::string_view why;    // appended to the requirement when it fails, may be empty

  static constexpr KeyRule greater(double bound) { return {Kind::greater, bound, 0.0, {}, {}}; }
  static constexpr KeyRule at_least(double bound) { return {Kind::at_least, bound, 0.0, {}, {}}; }
  static constexpr KeyRule inside(double low, double high) {
    return {Kind::inside, low, high, {}, {}};
  }
  static constexpr KeyRule greater_than_key(std::string_view key) {
    return {Kind::greater, 0.0, 0.0, key, {}};
  }
  static constexpr KeyRule at_least_key(std::string_view key) {
    return {Kind::at_least, 0.0, 0.0, key, {}};
  }
  bool holds(double value, double bound) const {
    if (kind == Kind::greater) return value > bound;
    if (kind == Kind::at_least) return value >= bound;
    return value > low && value < high;
  }
};

// `always`: checked whatever law the input chooses (so a wrong value is reported even
// while unused); `when_chosen`: checked only for inputs that choose the key's law, whose
// defaults need not satisfy the rule.
enum class KeyChecked { always, when_chosen };

struct LawKey {
  std::string_view name;  // within the contact table: "kn" is contact.kn
  double default_value = 0.0;
  std::string_view unit;  // SI, for the documentation
  KeyRule rule;
  KeyChecked checked = KeyChecked::always;
  std::string_view meaning;
};

// The value of every registered key, defaults first. Filled by the config layer, read by
// the parts' factories. Looking up a key that no part registered is a programming error
// (std::out_of_range).
class LawParameters {
 public:
  LawParameters();  // every key at its default
  double operator[](std::string_view key) const { return values_[index_of(key)]; }
  double& operator[](std::string_view key) { return values_[index_of(key)]; }

 private:
  static std::size_t index_of(std::string_view key);
  std::vector<double> values_;
};

}  // namespace granwave
