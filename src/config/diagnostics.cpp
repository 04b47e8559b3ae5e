// Locating problems for the user: which line of the file, or which --set, a key came from.
#include <cstdio>
#include <sstream>

#include "detail.hpp"

namespace granwave::config_detail {

const toml::node* Diagnostics::find(std::string_view key) const {
  return toml::at_path(root_, key).node();
}

// A key inherits the origin of the nearest override that set it or one of its ancestors:
// `--set 'packing={nx=0}'` is where packing.nx came from.
const std::string* Diagnostics::override_for(std::string_view key) const {
  std::string_view prefix = key;
  while (true) {
    if (auto it = origins_.find(prefix); it != origins_.end()) return &it->second;
    const auto dot = prefix.rfind('.');
    if (dot == std::string_view::npos) return nullptr;
    prefix = prefix.substr(0, dot);
  }
}

int Diagnostics::line_of(std::string_view key, const toml::node& node) const {
  // Override values keep the source region of the one-line document they were parsed from.
  return override_for(key) != nullptr ? 0 : static_cast<int>(node.source().begin.line);
}

void Diagnostics::fail(std::string_view key, const std::string& problem, const toml::node* node,
                       std::string_view locate_by) const {
  if (const std::string* text = override_for(key)) {
    throw InputError(file_, 0, std::string(key), problem + " (from " + *text + ")");
  }
  if (node == nullptr) node = find(key);
  if (node == nullptr && !locate_by.empty()) {
    // Missing, and asked for by a key that a --set gave: that option is where to look.
    if (const std::string* text = override_for(locate_by))
      throw InputError(file_, 0, std::string(key), problem + " (from " + *text + ")");
    node = find(locate_by);
  }
  const int line = node != nullptr ? static_cast<int>(node->source().begin.line) : 0;
  throw InputError(file_, line, std::string(key), problem);
}

void Diagnostics::reject(std::string_view key, const std::string& requirement,
                         std::string_view locate_by) const {
  const toml::node* node = find(key);
  std::string got = node != nullptr ? ", got " + describe(*node)
                                    : " (not set; the default value does not qualify)";
  if (si_factors_ != nullptr && node != nullptr) {
    const auto factor = si_factors_->find(key);
    if (factor != si_factors_->end() && factor->second != 1.0)
      got += " in reduced units, " + describe_scaled(*node, factor->second) + " in SI";
  }
  fail(key, requirement + got, nullptr, locate_by);
}

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string describe_scaled(const toml::node& node, double factor) {
  if (const auto* list = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < list->size(); ++i)
      out += (i > 0 ? ", " : "") + format_number(list->get(i)->value_or(0.0) * factor);
    return out + "]";
  }
  return format_number(node.value_or(0.0) * factor);
}

std::string describe(const toml::node& node) {
  if (node.is_table()) return "a table";
  std::ostringstream out;
  if (const auto* text = node.as_string()) {
    out << "string \"" << text->get() << "\"";
  } else if (const auto* number = node.as_floating_point()) {
    out << "floating-point " << format_number(number->get());
  } else if (const auto* array = node.as_array()) {
    out << "array [";
    for (std::size_t i = 0; i < array->size(); ++i) {
      out << (i > 0 ? ", " : "");
      const toml::node& entry = *array->get(i);
      if (const auto* x = entry.as_floating_point()) {
        out << format_number(x->get());
      } else if (const auto* text = entry.as_string()) {
        out << "\"" << text->get() << "\"";
      } else if (entry.is_table()) {
        out << "{...}";
      } else {
        entry.visit([&](const auto& e) { out << e; });
      }
    }
    out << "]";
  } else {
    node.visit([&](const auto& v) { out << node.type() << " " << v; });
  }
  return out.str();
}

}  // namespace granwave::config_detail
