// The common flags, bound the same way on every subcommand that takes them.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>

#include "granwave/app/cli.hpp"

namespace granwave {

void add_file(CLI::App& app, CommonOptions& o, const char* name, const char* description) {
  // Not CLI11-required: require_file says what is missing in the subcommand's words.
  app.add_option(name, o.file, description)->type_name("");
}

void require_file(const CommonOptions& o, const char* subcommand, const char* what) {
  if (o.file.empty()) throw UsageError{std::string(subcommand) + " needs " + what};
}

void add_out(CLI::App& app, CommonOptions& o, const char* name, const std::string& description,
             const char* optional_default) {
  CLI::Option* out = app.add_option("-o,--out", o.out, description)->type_name(name);
  // An empty name would silently mean "the default output" (or none): refuse it.
  out->check([](const std::string& value) {
    return value.empty() ? std::string("needs a file name, got an empty one") : std::string();
  });
  if (optional_default == nullptr) {
    out->required();
  } else {
    out->description(description + "\n(optional; default: " + optional_default + ")");
  }
}

void add_set(CLI::App& app, CommonOptions& o, const std::string& description) {
  app.add_option("--set", o.overrides, description)
      ->type_name("key=value")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false);  // one key=value per --set; the next word is not another
}

void add_json(CLI::App& app, CommonOptions& o, const std::string& description) {
  app.add_flag("--json", o.json, description);
}

void add_field(CLI::App& app, CommonOptions& o, const char* default_field,
               const std::string& description) {
  o.field = default_field;
  app.add_option("--field", o.field, description + " (default " + default_field + ")")
      ->type_name("NAME");
}

void add_verbosity(CLI::App& app, CommonOptions& o, const std::string& verbose) {
  CLI::Option* quiet = app.add_flag_callback(
      "-q,--quiet", [&o] { o.verbosity = Verbosity::quiet; },
      "print only warnings and errors: no summary, no progress line");
  CLI::Option* loud = app.add_flag_callback(
      "-v,--verbose", [&o] { o.verbosity = Verbosity::verbose; }, verbose);
  quiet->excludes(loud);
}

void add_log(CLI::App& app, CommonOptions& o) {
  app.add_option_function<std::string>(
         "--log",
         [&o](const std::string& path) {
           o.log = path;
           o.log_given = true;
         },
         "write the log (command line, build, effective input, time step,\n"
         "progress, timing breakdown) to FILE; `--log none` writes none\n"
         "(default: the output file with .h5 replaced by .log)")
      ->type_name("FILE");
}

int parse_positive_int(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < 1 || value > 1000000)
    throw UsageError{option + " needs a positive integer, not '" + text + "'"};
  return static_cast<int>(value);
}

bool is_utf8(const std::string& text) {
  // Bytes after a lead byte 110xxxxx, 1110xxxx, 11110xxx; 10xxxxxx never leads.
  auto continuation_bytes = [](unsigned char lead) -> int {
    if (lead < 0x80) return 0;
    if ((lead >> 5) == 0x6) return 1;
    if ((lead >> 4) == 0xe) return 2;
    if ((lead >> 3) == 0x1e) return 3;
    return -1;
  };
  for (std::size_t k = 0; k < text.size(); ++k) {
    const int extra = continuation_bytes(static_cast<unsigned char>(text[k]));
    if (extra < 0 || k + static_cast<std::size_t>(extra) >= text.size() + (extra == 0))
      return false;
    for (int j = 0; j < extra; ++j)
      if ((static_cast<unsigned char>(text[++k]) >> 6) != 0x2) return false;
  }
  return true;
}

void print_effective_input(const std::string& toml_text) {
  std::fprintf(stderr, "granwave: effective input (after --set):\n%s\n", toml_text.c_str());
}

}  // namespace granwave
