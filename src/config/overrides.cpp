// --set dotted.key=value: the value is read as TOML so numbers, booleans and arrays keep
// their type; anything that is not valid TOML (a bare word) is taken as a string.
#include <vector>

#include "detail.hpp"

namespace granwave::config_detail {
namespace {

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

std::vector<std::string> split_key(std::string_view key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(trim(key.substr(start, dot - start)));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

// The value as a one-entry table {v = value}, so it can be moved into the input tree.
toml::table parse_value(const std::string& value) {
  try {
    toml::table parsed = toml::parse("v = " + value, std::string_view("--set"));
    if (parsed.size() == 1 && parsed.contains("v")) return parsed;
  } catch (const toml::parse_error&) {
    // Not TOML: fall through to the bare-word reading.
  }
  toml::table as_string;
  as_string.insert("v", value);
  return as_string;
}

// Separates an override's assignment from the origin override_with_origin gave it (a
// control character no one types into a --set).
constexpr char kOriginMark = '\x1f';

// Forgets the origins of `key` and everything below it: the new value replaces them all.
void forget_below(OverrideOrigins& origins, const std::string& key) {
  for (auto it = origins.lower_bound(key); it != origins.end();) {
    const std::string& k = it->first;
    if (k.compare(0, key.size(), key) != 0) break;
    if (k.size() == key.size() || k[key.size()] == '.') {
      it = origins.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace

void apply_override(toml::table& root, const std::string& tagged, const std::string& file,
                    OverrideOrigins& origins) {
  const auto mark = tagged.find(kOriginMark);
  const std::string text = tagged.substr(0, mark);
  const std::string origin = mark == std::string::npos ? "--set " + text : tagged.substr(mark + 1);
  const auto equals = text.find('=');
  if (equals == std::string::npos) {
    throw InputError(file, 0, "", "--set " + text + ": expected key=value");
  }
  const std::string key = trim(std::string_view(text).substr(0, equals));
  const std::vector<std::string> parts = split_key(key);
  for (const std::string& part : parts) {
    if (part.empty()) {
      throw InputError(file, 0, key, "malformed dotted key (from " + origin + ")");
    }
  }
  // The canonical spelling, so origins match the keys validation asks about.
  std::string path;
  toml::table* table = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    path += (i > 0 ? "." : "") + parts[i];
    toml::node* child = table->get(parts[i]);
    if (child == nullptr) {
      child = table->insert(parts[i], toml::table{}).first->second.as_table();
      origins.emplace(path, origin);
    } else if (!child->is_table()) {
      throw InputError(file, 0, path,
                       "is " + describe(*child) + ", not a table (from " + origin + ")");
    }
    table = child->as_table();
  }
  path += (parts.size() > 1 ? "." : "") + parts.back();

  toml::table parsed = parse_value(trim(std::string_view(text).substr(equals + 1)));
  parsed.get("v")->visit(
      [&](auto& value) { table->insert_or_assign(parts.back(), std::move(value)); });
  forget_below(origins, path);
  origins[path] = origin;
}

}  // namespace granwave::config_detail

namespace granwave {

std::string override_with_origin(const std::string& assignment, const std::string& origin) {
  return assignment + config_detail::kOriginMark + origin;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace granwave
