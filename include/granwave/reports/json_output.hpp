#pragma once
// The one JSON writer of every `--json` output (docs/user-guide.md "JSON output"): one
// object on one line, keys in the order given, ", " and ": " between items as Python's
// json.dumps writes them. Numbers round-trip (the shortest text that reads back to the
// same double), NaN and infinities are null, strings are escaped by nlohmann-json and
// bytes that are not UTF-8 (a Latin-1 file name) become U+FFFD.
#include <nlohmann/json.hpp>
#include <string>

namespace granwave {

using JsonObject = nlohmann::ordered_json;

std::string json_text(const JsonObject& value);

// json_text and a newline on stdout.
void print_json(const JsonObject& value);

}  // namespace granwave
