#include "granwave/app/cli_parse.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>

#include "granwave/config/input.hpp"

namespace granwave {

namespace {

constexpr std::size_t kUsageWidth = 88;

bool is_number(const std::string& word) {
  char* end = nullptr;
  std::strtod(word.c_str(), &end);
  return !word.empty() && *end == '\0';
}

// An option-like word: "-x...", "--x..." but not a negative number or a lone "-".
bool looks_like_option(const std::string& word) {
  return word.size() > 1 && word[0] == '-' && !is_number(word);
}

// Flags expect no value (CLI11 gives them expected(0), not type size 0).
bool takes_value(const CLI::Option& op) { return op.get_expected_max() > 0; }

std::string long_name(const CLI::Option& op) {
  if (op.get_positional()) return op.get_name(true);
  if (!op.get_lnames().empty()) return "--" + op.get_lnames().front();
  return "-" + op.get_snames().front();
}

// "--out FILE.h5", "[--json]", "[--set key=value]..." as the usage line shows them.
std::string usage_word(const CLI::Option& op) {
  if (op.get_positional()) return op.get_name(true);
  std::string word = long_name(op);
  if (takes_value(op) && !op.get_type_name().empty()) word += " " + op.get_type_name();
  if (op.get_required()) return word;
  word = "[" + word + "]";
  if (takes_value(op) && op.get_expected_max() == CLI::detail::expected_max_vector_size)
    word += "...";
  return word;
}

std::vector<const CLI::Option*> options_in_order(const CLI::App& app) {
  std::vector<const CLI::Option*> out;
  for (const CLI::Option* op : app.get_options())
    if (op != app.get_help_ptr()) out.push_back(op);
  // Positionals first, then the options as declared.
  std::stable_partition(out.begin(), out.end(),
                        [](const CLI::Option* op) { return op->get_positional(); });
  return out;
}

std::string wrapped(const std::string& head, const std::vector<std::string>& words) {
  std::string out = head, line = head;
  const std::string indent(head.size(), ' ');
  for (const std::string& w : words) {
    if (line.size() + 1 + w.size() > kUsageWidth && line.size() > indent.size()) {
      out += "\n" + indent;
      line = indent;
    } else if (line.size() > 0) {
      out += " ";
      line += " ";
    }
    out += w;
    line += w;
  }
  return out + "\n";
}

// granwave's help layout: the usage line first, then what the subcommand does, then the
// options CLI11 formats from the same definitions.
class HelpFormatter : public CLI::Formatter {
 public:
  explicit HelpFormatter(bool petsc_options) : petsc_options_(petsc_options) { column_width(32); }
  std::string make_usage(const CLI::App* app, std::string) const override {
    return subcommand_usage(*app, petsc_options_);
  }
  // The value's name and REQUIRED; exclusions and the like are said in the descriptions.
  std::string make_option_opts(const CLI::Option* op) const override {
    std::string opts;
    if (takes_value(*op) && !op->get_type_name().empty()) opts += " " + op->get_type_name();
    if (takes_value(*op) && op->get_expected_max() == CLI::detail::expected_max_vector_size)
      opts += " ...";
    if (op->get_required()) opts += " (required)";
    return opts;
  }
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode) const override {
    std::string help = make_usage(app, name) + "\n" + app->get_description() + "\n";
    help += make_positionals(app) + make_groups(app, CLI::AppFormatMode::Normal);
    const std::string footer = app->get_footer();
    if (!footer.empty()) help += "\n" + footer + "\n";
    return help;
  }

 private:
  bool petsc_options_;
};

// A value-taking option given last or followed by another option: CLI11 would say
// "1 required TEXT missing"; say it in the subcommand's words.
void check_values(const CLI::App& app, const std::vector<std::string>& words) {
  for (std::size_t k = 0; k < words.size(); ++k) {
    const std::string& word = words[k];
    if (word == "--") return;
    if (!looks_like_option(word) || word.find('=') != std::string::npos) continue;
    for (const CLI::Option* op : options_in_order(app)) {
      if (op->get_positional() || !takes_value(*op) || !op->check_name(word)) continue;
      if (k + 1 == words.size() || looks_like_option(words[k + 1]))
        throw UsageError{long_name(*op) + " needs a value"};
    }
  }
}

UsageError extras_error(const CLI::App& app, const std::string& name,
                        const std::vector<std::string>& extras) {
  std::vector<std::string> known;
  for (const CLI::Option* op : app.get_options())
    if (!op->get_positional()) known.push_back(long_name(*op));
  for (const std::string& extra : extras) {
    if (!looks_like_option(extra)) continue;
    const std::string suggestion = closest_name(extra.substr(0, extra.find('=')), known);
    std::string message = "unknown option '" + extra + "'";
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
    return UsageError{message};
  }
  for (const CLI::Option* op : app.get_options())
    if (op->get_positional())
      return UsageError{"more than one input file ('" + op->as<std::string>() + "', '" +
                        extras.front() + "')"};
  return UsageError{name + " takes no input file, got '" + extras.front() + "'"};
}

}  // namespace

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

DefinedSubcommand define_subcommand(const Subcommand& s) {
  DefinedSubcommand d;
  d.app = std::make_unique<CLI::App>(s.summary, std::string("granwave ") + s.name);
  d.app->set_help_flag("-h,--help", "print this help and exit");
  d.app->allow_extras();  // reported by parse_subcommand, with a suggestion
  // An option given twice: the last one counts (--set keeps all, see add_set).
  d.app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  d.app->formatter(std::make_shared<HelpFormatter>(s.petsc_options));
  d.run = s.define(*d.app);
  return d;
}

std::string subcommand_usage(const CLI::App& app, bool petsc_options) {
  std::vector<std::string> words;
  for (const CLI::Option* op : options_in_order(app)) words.push_back(usage_word(*op));
  if (petsc_options) words.push_back("[-eps_* -st_* ... | -- PETSc/SLEPc options]");
  return wrapped("usage: " + app.get_name(), words);
}

std::string required_arguments(const CLI::App& app) {
  std::string out;
  for (const CLI::Option* op : options_in_order(app))
    if (op->get_positional() || op->get_required()) out += " " + usage_word(*op);
  return out;
}

std::string subcommand_help(const CLI::App& app) { return app.help(); }

std::vector<std::string> take_petsc_options(std::vector<std::string>& words) {
  static const char* const kPrefixes[] = {"-eps_", "-st_", "-ksp_", "-pc_",  "-mat_",    "-bv_",
                                          "-ds_",  "-rg_", "-fn_",  "-log_", "-options_"};
  auto is_petsc = [](const std::string& w) {
    return std::any_of(std::begin(kPrefixes), std::end(kPrefixes),
                       [&](const char* p) { return w.rfind(p, 0) == 0; });
  };
  std::vector<std::string> ours, petsc;
  for (std::size_t k = 0; k < words.size(); ++k) {
    if (words[k] == "--") {
      petsc.insert(petsc.end(), words.begin() + static_cast<long>(k) + 1, words.end());
      break;
    }
    if (!is_petsc(words[k])) {
      ours.push_back(words[k]);
      continue;
    }
    petsc.push_back(words[k]);
    if (k + 1 < words.size() && words[k + 1] != "--" && !looks_like_option(words[k + 1]))
      petsc.push_back(words[++k]);
  }
  words = ours;
  return petsc;
}

bool parse_subcommand(CLI::App& app, const std::string& name, std::vector<std::string> words) {
  check_values(app, words);
  std::reverse(words.begin(), words.end());  // CLI11 takes them last first
  try {
    app.parse(words);
  } catch (const CLI::CallForHelp&) {
    return false;
  } catch (const CLI::RequiredError&) {
    // A mistyped option first: it may be the required one (--otu for --out).
    if (!app.remaining().empty()) throw extras_error(app, name, app.remaining());
    for (const CLI::Option* op : options_in_order(app))
      if (op->get_required() && op->count() == 0)
        throw UsageError{name + " needs " + usage_word(*op)};
    throw UsageError{name + ": a required argument is missing"};
  } catch (const CLI::ParseError& e) {
    throw UsageError{e.what()};
  }
  const std::vector<std::string> extras = app.remaining();
  if (!extras.empty()) throw extras_error(app, name, extras);
  return true;
}

}  // namespace granwave
