// load_analysis_settings: the [analysis] table of a run file's stored input, with the
// overrides `granwave analyze --set analysis.key=value` gives, checked like any input.
#include <string_view>

#include "detail.hpp"
#include "granwave/config/input.hpp"

namespace granwave {

AnalysisInput load_analysis_settings(const std::string& stored_toml, const std::string& origin,
                                     const std::vector<std::string>& overrides) {
  toml::table stored;
  try {
    stored = toml::parse(stored_toml, origin);
  } catch (const toml::parse_error& e) {
    throw InputError(origin, static_cast<int>(e.source().begin.line), "",
                     "stored input is not valid TOML: " + std::string(e.description()));
  }
  // Only [analysis] matters here: the rest describes a run that is over (and may name
  // files that no longer exist).
  toml::table root;
  if (const toml::table* analysis = stored["analysis"].as_table())
    root.insert("analysis", *analysis);
  config_detail::OverrideOrigins origins;
  for (const std::string& text : overrides) {
    if (!std::string_view(text).starts_with("analysis."))
      throw InputError(origin, 0, text.substr(0, text.find('=')),
                       "analyze accepts only analysis.* overrides (from --set " + text + ")");
    config_detail::apply_override(root, text, origin, origins);
  }
  const config_detail::Diagnostics diag(origin, root, origins);
  config_detail::check_unknown_keys(root, diag);
  Input in;
  config_detail::read_fields(root, in, diag);
  config_detail::validate_analysis(in.analysis, diag);
  return in.analysis;
}

}  // namespace granwave
