#include "granwave/reports/json_output.hpp"

#include <cstdio>

namespace granwave {

namespace {

void append(std::string& out, const JsonObject& value) {
  if (value.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, item] : value.items()) {
      out += first ? "" : ", ";
      first = false;
      append(out, JsonObject(key));
      out += ": ";
      append(out, item);
    }
    out += '}';
  } else if (value.is_array()) {
    out += '[';
    for (std::size_t k = 0; k < value.size(); ++k) {
      out += k ? ", " : "";
      append(out, value[k]);
    }
    out += ']';
  } else {
    out += value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
}

}  // namespace

std::string json_text(const JsonObject& value) {
  std::string out;
  append(out, value);
  return out;
}

void print_json(const JsonObject& value) {
  const std::string text = json_text(value) + "\n";
  std::fputs(text.c_str(), stdout);
}

}  // namespace granwave
