// Unknown keys are errors, not warnings: a misspelt `contact.kn` would otherwise silently
// run with the default stiffness.
#include <algorithm>
#include <limits>
#include <vector>

#include "detail.hpp"

namespace granwave::config_detail {
namespace {

struct Unknown {
  std::string key;
  const toml::node* node;
};

std::string_view last_component(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

std::string_view parent_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : key.substr(0, dot);
}

// A hint for the two common slips: a typo inside the right table (`contact.kn_`), or the
// right name in the wrong table (`packing.density` for particles.density).
std::string suggestion(std::string_view key, const std::vector<std::string>& known) {
  const std::string_view name = last_component(key);
  const std::string* best = nullptr;
  std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const std::string& candidate : known) {
    if (parent_of(candidate) != parent_of(key)) continue;
    const std::size_t distance = edit_distance(name, last_component(candidate));
    if (distance < best_distance) {
      best = &candidate;
      best_distance = distance;
    }
  }
  if (best == nullptr) {
    for (const std::string& candidate : known) {
      if (last_component(candidate) == name) best = &candidate;
    }
  }
  return best != nullptr ? "; did you mean '" + *best + "'?" : "";
}

void collect_unknown(const toml::table& table, const std::string& prefix,
                     const std::vector<std::string>& known, const Diagnostics& diag,
                     std::vector<Unknown>& unknown) {
  for (const auto& [name, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (is_known_table(key)) {
      if (!node.is_table()) diag.fail(key, "expected a table, got " + describe(node), &node);
      collect_unknown(*node.as_table(), key, known, diag, unknown);
    } else if (std::find(known.begin(), known.end(), key) == known.end()) {
      unknown.push_back({key, &node});
    }
  }
}

}  // namespace

void check_unknown_keys(const toml::table& root, const Diagnostics& diag) {
  const std::vector<std::string> known = known_keys();
  std::vector<Unknown> unknown;
  collect_unknown(root, "", known, diag, unknown);
  if (unknown.empty()) return;

  // Report the first one in the file (command-line ones, without a line, last); the user
  // fixes them one by one, so mention how many more there are.
  const auto line_of = [&](const Unknown& u) {
    const int line = diag.line_of(u.key, *u.node);
    return line > 0 ? line : std::numeric_limits<int>::max();
  };
  const Unknown& first = *std::min_element(
      unknown.begin(), unknown.end(),
      [&](const Unknown& a, const Unknown& b) { return line_of(a) < line_of(b); });
  std::string problem = first.node->is_table() ? "unknown table" : "unknown key";
  std::vector<std::string> names = known;
  for (std::string& table : known_tables()) names.push_back(std::move(table));
  problem += suggestion(first.key, names);
  if (unknown.size() > 1) {
    problem += " (and " + std::to_string(unknown.size() - 1) + " more unknown key" +
               (unknown.size() > 2 ? "s" : "") + ")";
  }
  diag.fail(first.key, problem, first.node);
}

}  // namespace granwave::config_detail

namespace granwave {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

}  // namespace granwave
