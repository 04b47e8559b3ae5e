#pragma once
// Private pieces of the config layer, shared between its translation units. Not installed:
// code outside src/config/ uses granwave/config/input.hpp only.
#include <toml++/toml.h>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "granwave/config/input.hpp"

namespace granwave::config_detail {

using Vec3 = std::array<double, 3>;
using Axes = std::array<bool, 3>;                // read from a list of axis names: ["x", "y"]
using IntLists = std::vector<std::vector<int>>;  // read from an array of integer arrays
using Strings = std::vector<std::string>;

// Where the value of one key lives in an Input.
using Target = std::variant<double*, int*, std::uint64_t*, bool*, std::string*,
                            std::optional<double>*, std::optional<int>*, Vec3*, std::vector<int>*,
                            std::optional<std::vector<int>>*, Axes*, IntLists*, Strings*>;

struct Field {
  std::string_view key;  // full dotted key
  Target target;
};

// Every accepted key with the member of `in` it sets, in documentation order.
std::vector<Field> fields_of(Input& in);

// The input key of a contact-law part's key: "kn" -> "contact.kn".
inline std::string contact_key(std::string_view name) { return "contact." + std::string(name); }
// contact_key of every registered key, in the registry's order.
const std::vector<std::string>& contact_law_key_names();

// The [walls.<name>] and [units] keys (walls_schema.cpp), part of fields_of.
std::vector<Field> wall_fields(WallsInput& walls);
std::vector<Field> unit_fields(UnitsInput& units);
// "walls.x_lower", ... in kWallNames order, and the key `name` of wall number `wall`.
const std::vector<std::string>& wall_table_names();
std::string wall_key(std::size_t wall, std::string_view name);

// The complete input, defaults included, as TOML (the run file's `input` attribute).
std::string effective_toml(const Input& in);

// For every dotted key set or created by an override, where it came from as the user would
// recognise it ("--set k=v", "--out FILE"). Errors about such keys point there instead of at
// a line of the file.
using OverrideOrigins = std::map<std::string, std::string, std::less<>>;

// Applies one "dotted.key=value" override to `root`, creating intermediate tables.
void apply_override(toml::table& root, const std::string& text, const std::string& file,
                    OverrideOrigins& origins);

// The SI size of one reduced unit of every key that a reduced input set and that was
// converted (units.cpp); empty for an SI input.
using SiFactors = std::map<std::string, double, std::less<>>;

// Turns a problem with a key into an InputError that points at where the user wrote the key:
// a line of the input file or a --set option.
class Diagnostics {
 public:
  Diagnostics(std::string file, const toml::table& root, const OverrideOrigins& origins)
      : file_(std::move(file)), root_(root), origins_(origins) {}

  const std::string& file() const { return file_; }
  // The node at a dotted key of the effective input, or nullptr when the key is absent.
  const toml::node* find(std::string_view key) const;

  // The file line to report for `key` (held in `node`): 0 when it came from a --set.
  int line_of(std::string_view key, const toml::node& node) const;

  // `problem` is about `key`; its location is taken from `node` (an array entry, say) when
  // given, else from the key itself, else (key absent) from `locate_by`.
  [[noreturn]] void fail(std::string_view key, const std::string& problem,
                         const toml::node* node = nullptr, std::string_view locate_by = {}) const;
  // A value that violates `requirement` ("must be > 0"); appends the offending value, as
  // written and, for a converted reduced value, in SI (what the rules compare).
  [[noreturn]] void reject(std::string_view key, const std::string& requirement,
                           std::string_view locate_by = {}) const;
  // The conversion factors of a reduced input, for reject's SI values; kept by reference.
  void use_si_factors(const SiFactors& factors) { si_factors_ = &factors; }

 private:
  const std::string* override_for(std::string_view key) const;

  std::string file_;
  const toml::table& root_;
  const OverrideOrigins& origins_;
  const SiFactors* si_factors_ = nullptr;
};

// A short human rendering of a value for messages: `string "abc"`, `integer 4`, `a table`.
std::string describe(const toml::node& node);
// A number (or an array of numbers) times `factor`: a reduced value in SI.
std::string describe_scaled(const toml::node& node, double factor);
// A number as people write it in input files (1e-06, 0.5), not toml++'s 17 digits.
std::string format_number(double value);

// Every accepted leaf key (dotted), and whether a dotted key names an accepted table.
std::vector<std::string> known_keys();
std::vector<std::string> known_tables();
bool is_known_table(std::string_view key);

// Rejects keys and tables that granwave does not know, before any value is looked at, so a
// misspelt key is reported as such rather than as a missing or default value.
void check_unknown_keys(const toml::table& root, const Diagnostics& diag);
// Copies every known key present in `root` into `in`, checking its type.
void read_fields(const toml::table& root, Input& in, const Diagnostics& diag);
// Sets `enabled` on every wall whose table is present.
void mark_present_walls(WallsInput& walls, const Diagnostics& diag);
// [units]: system one of "si", "reduced"; unit sizes > 0 and only with "reduced".
void validate_units(const UnitsInput& units, const Diagnostics& diag);
// Multiplies every real-valued key the input sets by its reduced unit's SI size (nothing
// for an SI input), and returns the factors used.
SiFactors convert_to_si(Input& in, const Diagnostics& diag);
// Refuses converted values no granular sample has (a density of 2e6 kg/m^3): an SI value
// in a reduced input.
void check_plausibly_reduced(const Input& in, const Diagnostics& diag, const SiFactors& factors);
// The range and consistency rules; `in` holds the values after read_fields (in SI).
void validate(const Input& in, const Diagnostics& diag);
// The rules of [analysis] alone (part of validate; also used by load_analysis_settings).
void validate_analysis(const AnalysisInput& analysis, const Diagnostics& diag);

}  // namespace granwave::config_detail
