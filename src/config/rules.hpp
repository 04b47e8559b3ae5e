#pragma once
// The rule checker shared by the rule files of the config layer (rules.cpp,
// packing_rules.cpp, walls_rules.cpp). Not installed.
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "detail.hpp"

namespace granwave::config_detail {

// Each failed check throws the InputError that points at its key (Diagnostics), so a rule
// is one line.
class Rules {
 public:
  explicit Rules(const Diagnostics& diag) : diag_(diag) {}

  // `requirement` says what must hold; the offending value is appended to the message.
  void require(std::string_view key, bool holds, const std::string& requirement,
               std::string_view locate_by = {}) const {
    if (!holds) diag_.reject(key, requirement, locate_by);
  }
  // For a key that must be given: no value is appended, since there may be none.
  void need(std::string_view key, bool holds, const std::string& problem,
            std::string_view locate_by) const {
    if (!holds) diag_.fail(key, problem, nullptr, locate_by);
  }
  void one_of(std::string_view key, const std::string& value,
              const std::vector<std::string_view>& allowed) const {
    if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
    std::string list;
    for (std::string_view name : allowed) {
      list += (list.empty() ? "\"" : ", \"") + std::string(name) + "\"";
    }
    diag_.reject(key, "must be one of " + list);
  }
  // Range check of every entry of an integer list, reported at the offending entry.
  void each_in(std::string_view key, const std::vector<int>& values, int lo, int hi,
               const std::string& why) const {
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i] >= lo && values[i] <= hi) continue;
      const toml::node* list = diag_.find(key);
      const toml::node* entry =
          list != nullptr && list->is_array() ? list->as_array()->get(i) : nullptr;
      diag_.fail(key,
                 "entry " + std::to_string(values[i]) + " is outside [" + std::to_string(lo) +
                     ", " + std::to_string(hi) + "]" + why,
                 entry);
    }
  }

 private:
  const Diagnostics& diag_;
};

inline std::string num(double value) { return format_number(value); }

// The [packing] table and its [packing.polydispersity].
void validate_packing(const Rules& r, const PackingInput& p, const Diagnostics& diag);
// The [walls.<name>] tables, and the wall_cosine source's keys (walls_rules.cpp).
void validate_walls(const Rules& r, const Input& in, const Diagnostics& diag);
void validate_wall_source(const Rules& r, const Input& in, const Diagnostics& diag);

}  // namespace granwave::config_detail
