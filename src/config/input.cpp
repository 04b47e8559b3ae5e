// load_input: read the file, apply --set overrides, then check keys, types, units and
// ranges in that order, so the first error reported is the most fundamental one.
#include "granwave/config/input.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "detail.hpp"

namespace granwave {
namespace {

std::string compose_message(const std::string& file, int line, const std::string& key,
                            const std::string& problem) {
  std::string message = file;
  if (line > 0) {
    message += ':';
    message += std::to_string(line);  // appended separately: GCC 12 -Wrestrict false positive
  }
  if (!message.empty()) message += ": ";
  if (!key.empty()) message += "key '" + key + "': ";
  return message + problem;
}

toml::table parse_input_file(const std::string& path) {
  // Checked up front because toml++ reports an unopenable file without the OS's reason.
  // Only a regular file: /dev/zero would read as an endless empty input and a FIFO would
  // block forever, and neither can be the input a run file records.
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) {
    throw InputError(path, 0, "", "cannot open input file: it is a directory");
  }
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw InputError(path, 0, "", "cannot open input file: it is not a regular file");
  }
  if (!std::ifstream(path)) {
    throw InputError(path, 0, "", std::string("cannot open input file: ") + std::strerror(errno));
  }
  constexpr std::uintmax_t kLargestInput = 16u << 20;  // a hand-written input is a few kB
  if (std::filesystem::file_size(path, error) > kLargestInput) {
    throw InputError(path, 0, "", "cannot read input file: larger than 16 MiB, not an input");
  }
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, static_cast<int>(e.source().begin.line), "",
                     "TOML syntax error: " + std::string(e.description()));
  }
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, const std::string& what)
    : std::runtime_error(compose_message(file, line, key, what)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

InputError Input::error(const std::string& key, const std::string& problem) const {
  const auto it = key_lines.find(key);
  const auto set = key_overrides.find(key);
  const std::string where = set == key_overrides.end() ? "" : " (from " + set->second + ")";
  return InputError(source_file, it == key_lines.end() ? 0 : it->second, key, problem + where);
}

Input load_input(const std::string& path, const std::vector<std::string>& overrides) {
  toml::table root = parse_input_file(path);
  config_detail::OverrideOrigins origins;
  for (const std::string& text : overrides) {
    config_detail::apply_override(root, text, path, origins);
  }

  config_detail::Diagnostics diag(path, root, origins);
  config_detail::check_unknown_keys(root, diag);
  Input in;
  config_detail::read_fields(root, in, diag);
  // Reduced units become SI before any rule, so the rules and everything after them see SI.
  config_detail::validate_units(in.units, diag);
  const config_detail::SiFactors factors = config_detail::convert_to_si(in, diag);
  diag.use_si_factors(factors);
  config_detail::check_plausibly_reduced(in, diag, factors);
  config_detail::validate(in, diag);

  in.source_file = path;
  for (const std::string& key : config_detail::known_keys())
    if (const toml::node* node = diag.find(key)) in.key_lines[key] = diag.line_of(key, *node);
  // The engine's wall checks (a wall that overlaps particles) name the wall's table.
  for (const std::string& table : config_detail::wall_table_names())
    if (const toml::node* node = diag.find(table)) in.key_lines[table] = diag.line_of(table, *node);
  for (const auto& [key, text] : origins) in.key_overrides[key] = text;
  in.toml_text = config_detail::effective_toml(in);
  return in;
}

}  // namespace granwave
