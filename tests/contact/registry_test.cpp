// The contact-law registry: every registered part's name, keys, rules, factory, tangent
// stiffness and time-step estimate, checked against the parts themselves.
#include "granwave/contact/registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace granwave {
namespace {

std::vector<std::string> key_names(std::span<const LawKey> keys) {
  std::vector<std::string> names;
  for (const LawKey& key : keys) names.emplace_back(key.name);
  return names;
}

const LawKey& registered(std::string_view name) {
  const std::vector<LawKey>& keys = registered_law_keys();
  const auto it =
      std::find_if(keys.begin(), keys.end(), [&](const LawKey& k) { return k.name == name; });
  if (it == keys.end()) throw std::out_of_range(std::string(name));
  return *it;
}

// Parameters every registered law accepts: the defaults, with Luding's made valid.
LawParameters valid_parameters(double kt) {
  LawParameters p;
  p["k1"] = 5e4, p["k2"] = 1e5, p["kc"] = 2e4, p["phi_f"] = 0.05, p["kt"] = kt;
  return p;
}

// `names` without the entries that are not in `known`: what a test of today's laws sees of
// a registry that may have grown since.
template <class Name>
std::vector<std::string> among(const std::vector<Name>& names,
                               const std::vector<std::string>& known) {
  std::vector<std::string> out;
  for (const Name& name : names)
    if (std::find(known.begin(), known.end(), name) != known.end()) out.emplace_back(name);
  return out;
}

TEST(ContactRegistry, KeysAreThePublicInterfaceInDocumentationOrder) {
  // The input keys are a public interface: a new law may add keys, never move these.
  const std::vector<std::string> keys{"kn",   "kh", "gamma_n", "kt", "gamma_t", "mu_s",
                                      "mu_d", "k1", "k2",      "kc", "phi_f"};
  EXPECT_EQ(among(key_names(registered_law_keys()), keys), keys);
  const LawParameters defaults;
  for (const LawKey& key : registered_law_keys())
    EXPECT_EQ(defaults[key.name], key.default_value) << key.name;
  EXPECT_THROW(defaults["no_such_key"], std::out_of_range);
}

TEST(ContactRegistry, NamesRoundTripAndAreUnique) {
  const std::vector<std::string> normal{"linear", "hertz", "luding"};
  EXPECT_EQ(among(normal_law_names(), normal), normal);
  std::vector<std::string> seen;
  for (const NormalLawEntry& law : normal_laws()) {
    EXPECT_EQ(find_normal_law(law.name), &law);
    EXPECT_EQ(std::count(seen.begin(), seen.end(), law.name), 0) << law.name;
    seen.emplace_back(law.name);
  }
  EXPECT_EQ(find_normal_law("no_such_law"), nullptr);
  EXPECT_EQ(among(normal_law_names(Linearisation::elastic), normal),
            (std::vector<std::string>{"linear", "hertz"}));
  EXPECT_EQ(among(normal_law_names(Linearisation::constant), normal),
            (std::vector<std::string>{"linear"}));
  std::vector<std::string> tangential;
  for (const TangentialLawEntry& law : tangential_laws()) tangential.emplace_back(law.name);
  const std::vector<std::string> known{"frictionless", "coulomb_spring"};
  EXPECT_EQ(among(tangential, known), known);
}

TEST(ContactRegistry, EveryPartKeyIsRegisteredOnceWithItsRule) {
  std::vector<std::span<const LawKey>> part_keys{shared_normal_keys()};
  for (const NormalLawEntry& law : normal_laws()) part_keys.push_back(law.keys);
  for (const TangentialLawEntry& law : tangential_laws()) part_keys.push_back(law.keys);
  const std::vector<std::string> all = key_names(registered_law_keys());
  for (std::span<const LawKey> keys : part_keys)
    for (const LawKey& key : keys) {
      EXPECT_EQ(std::count(all.begin(), all.end(), key.name), 1) << key.name;
      EXPECT_EQ(registered(key.name).rule.kind, key.rule.kind) << key.name;
      if (!key.rule.other.empty()) {
        EXPECT_NO_THROW(registered(key.rule.other)) << key.name;
      }
      // A key checked whatever the law must accept its own default.
      const LawParameters defaults;
      const double bound = key.rule.other.empty() ? key.rule.low : defaults[key.rule.other];
      if (key.checked == KeyChecked::always) {
        EXPECT_TRUE(key.rule.holds(key.default_value, bound)) << key.name;
      }
    }
}

TEST(ContactRegistry, RulesCompareAsStated) {
  EXPECT_TRUE(KeyRule::greater(0.0).holds(1e-9, 0.0));
  EXPECT_FALSE(KeyRule::greater(0.0).holds(0.0, 0.0));
  EXPECT_TRUE(KeyRule::at_least(0.0).holds(0.0, 0.0));
  EXPECT_FALSE(KeyRule::at_least(0.0).holds(-1e-9, 0.0));
  EXPECT_TRUE(KeyRule::inside(0.0, 1.0).holds(0.5, 0.0));
  EXPECT_FALSE(KeyRule::inside(0.0, 1.0).holds(1.0, 0.0));
  EXPECT_FALSE(KeyRule::inside(0.0, 1.0).holds(0.0, 0.0));
  // Luding's k2 > k1: the bound is the other key's value.
  EXPECT_EQ(registered("k2").rule.other, "k1");
  EXPECT_FALSE(registered("k2").rule.holds(1.0, 2.0));
  EXPECT_EQ(registered("mu_s").rule.other, "mu_d");
}

TEST(ContactRegistry, FactoryComposesTheNamedPartsWithTheirValues) {
  for (const double kt : {0.0, 2e4}) {
    const LawParameters p = valid_parameters(kt);
    const TangentialLawEntry& tangential = tangential_law_for(p);
    EXPECT_EQ(tangential.name, kt > 0.0 ? "coulomb_spring" : "frictionless");
    EXPECT_EQ(tangential.active, kt > 0.0);
    for (const NormalLawEntry& normal : normal_laws()) {
      const AnyContactLaw law = normal.make(p, 0.25);
      std::visit(
          [&](const auto& l) {
            using Law = std::decay_t<decltype(l)>;
            EXPECT_EQ(Law::NormalType::name, normal.name);
            EXPECT_EQ(Law::TangentialType::name, tangential.name);
            EXPECT_EQ(l.lever_share, 0.25);
            EXPECT_EQ(l.tangential.tangent_stiffness(), kt);
          },
          law);
    }
  }
  EXPECT_EQ(std::get<LinearFrictional>(find_normal_law("linear")->make(valid_parameters(3e4), 0.5))
                .normal.kn,
            1e5);
}

// d f/d delta of the law's own force, by a central difference.
double force_slope(const AnyContactLaw& law, double delta, double h) {
  return std::visit(
      [&](const auto& l) {
        std::array<double, 8> before{}, after{};
        const double up = l.normal.force(delta + h, 0.0, 5e-4, before.data()).force;
        const double down = l.normal.force(delta - h, 0.0, 5e-4, after.data()).force;
        return (up - down) / (2.0 * h);
      },
      law);
}

TEST(ContactRegistry, TangentStiffnessIsTheSlopeOfTheForce) {
  const LawParameters p = valid_parameters(0.0);
  for (const NormalLawEntry& normal : normal_laws()) {
    if (normal.linearisation == Linearisation::none) continue;
    for (const double delta : {1e-7, 1e-6, 1e-5}) {
      const StaticContact rest = normal.at_rest(p, delta);
      const double slope = force_slope(normal.make(p, 0.5), delta, 1e-3 * delta);
      EXPECT_NEAR(rest.stiffness, slope, 1e-6 * slope) << normal.name << " at " << delta;
      EXPECT_EQ(normal.time_step_stiffness(p, delta), rest.stiffness) << normal.name;
      if (normal.linearisation == Linearisation::constant) {
        EXPECT_EQ(rest.stiffness, normal.at_rest(p, 2.0 * delta).stiffness) << normal.name;
      }
    }
  }
}

TEST(ContactRegistry, HystereticLawsTimeStepStiffnessBoundsEverySlope) {
  const LawParameters p = valid_parameters(0.0);
  const NormalLawEntry& luding = *find_normal_law("luding");
  const AnyContactLaw law = luding.make(p, 0.5);
  // First loading rises at k1 (a fresh history), below the k2 of the time step.
  const double slope = force_slope(law, 1e-5, 1e-8);
  EXPECT_NEAR(slope, p["k1"], 1e-6 * p["k1"]);
  EXPECT_EQ(luding.time_step_stiffness(p, 1e-5), p["k2"]);
  EXPECT_GE(luding.time_step_stiffness(p, 1e-5), slope);
}

TEST(ContactRegistry, TangentialStiffnessIsTheSlopeOfAStickingSpring) {
  const double n[3] = {0.0, 0.0, 1.0}, dt = 1e-7;
  for (const double kt : {0.0, 2e4}) {
    const LawParameters p = valid_parameters(kt);
    const TangentialLawEntry& entry = tangential_law_for(p);
    std::visit(
        [&](const auto& l) {
          // A displacement v dt from a relaxed spring, far below the Coulomb limit.
          const double vt[3] = {1e-3, 0.0, 0.0};
          std::array<double, 8> history{};
          const TangentialResult r = l.tangential.force(n, vt, 1e3, dt, history.data());
          EXPECT_NEAR(-r.force[0] / (vt[0] * dt), entry.tangent_stiffness(p), 1e-9 * (kt + 1.0));
        },
        find_normal_law("linear")->make(p, 0.5));
  }
}

TEST(ContactRegistry, LinearContactDurationIsTheAnalyticHalfPeriod) {
  LawParameters p;
  p["kn"] = 1e5;
  const double m = 0.5 * 8.4e-6;  // half the mass of a 1 mm glass bead
  const NormalLawEntry& linear = *find_normal_law("linear");
  EXPECT_NEAR(contact_duration(linear, p, 1e-6, m), std::numbers::pi * std::sqrt(m / 1e5),
              1e-12 * std::sqrt(m / 1e5));
  // Damped: the half period of the damped oscillator, pi / (omega_0 sqrt(1 - zeta^2)).
  p["gamma_n"] = 0.2;
  const double zeta = 0.2 / (2.0 * std::sqrt(1e5 * m));
  const double damped = std::numbers::pi / (std::sqrt(1e5 / m) * std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR(contact_duration(linear, p, 1e-6, m), damped, 1e-12 * damped);
  // Overdamped: no bounce, but the spring still sets the time scale.
  p["gamma_n"] = 10.0;
  EXPECT_NEAR(contact_duration(linear, p, 1e-6, m), std::numbers::pi * std::sqrt(m / 1e5),
              1e-12 * std::sqrt(m / 1e5));
}

TEST(ContactRegistry, HertzContactDurationUsesItsStiffnessAtTheOverlap) {
  LawParameters p;
  const NormalLawEntry& hertz = *find_normal_law("hertz");
  const double m = 4.2e-6, delta = 1e-6;
  const double k = 1.5 * p["kh"] * std::sqrt(delta);
  const double expected = std::numbers::pi * std::sqrt(m / k);
  EXPECT_NEAR(contact_duration(hertz, p, delta, m), expected, 1e-12 * expected);
  EXPECT_EQ(hertz.time_step_stiffness(p, -1e-6), 0.0);  // no overlap, no stiffness
}

}  // namespace
}  // namespace granwave
