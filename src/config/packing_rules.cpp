// The rules of [packing] and [packing.polydispersity]. Keys read by one packing type only
// are refused with the others, as packing.orientation is: a lattice spacing given to the
// FCC bar would otherwise be silently unused. Keys of the radius distribution not chosen
// are ignored, as the contact laws' are.
#include <cmath>
#include <filesystem>
#include <numbers>

#include "rules.hpp"

namespace granwave::config_detail {
namespace {

constexpr std::string_view kGaussian = " for packing.polydispersity.distribution = \"gaussian\"";
// Below this share of the normal inside the cut, drawing a radius takes over 100 draws.
constexpr double kLeastKeptShare = 0.01;

bool gaussian_radii(const PolydispersityInput& poly) {
  return poly.enabled && poly.distribution == "gaussian";
}

// The largest radius the packing can draw (RadiusDistribution::largest of the packing layer).
double largest_radius(const PackingInput& p) {
  const PolydispersityInput& poly = p.polydispersity;
  if (!poly.enabled) return p.radius;
  return gaussian_radii(poly) ? poly.max_radius : p.radius + poly.half_width;
}

// The probability that a normal deviate of mean `mean` and deviation `std_dev` lies in
// [lo, hi].
double normal_share(double mean, double std_dev, double lo, double hi) {
  const double scale = std_dev * std::numbers::sqrt2;
  return 0.5 * (std::erfc((lo - mean) / scale) - std::erfc((hi - mean) / scale));
}

void validate_gaussian(const Rules& r, const PackingInput& p, const Diagnostics& diag) {
  const PolydispersityInput& poly = p.polydispersity;
  const std::string gaussian(kGaussian);
  r.need("packing.polydispersity.distribution", p.type != "fcc",
         "\"gaussian\" needs packing.type = \"random_loose\": the FCC bar's lattice leaves "
         "room for weak uniform polydispersity (half_width) only",
         {});
  for (const char* key : {"packing.polydispersity.std_dev", "packing.polydispersity.min_radius",
                          "packing.polydispersity.max_radius"})
    r.need(key, diag.find(key) != nullptr, "is required" + gaussian,
           "packing.polydispersity.distribution");
  r.require("packing.polydispersity.std_dev", poly.std_dev > 0, "must be > 0" + gaussian);
  r.require("packing.polydispersity.min_radius", poly.min_radius > 0, "must be > 0");
  r.require("packing.polydispersity.min_radius", poly.min_radius < p.radius,
            "must be < packing.radius (" + num(p.radius) + "), the mean radius");
  r.require("packing.polydispersity.max_radius", poly.max_radius > p.radius,
            "must be > packing.radius (" + num(p.radius) + "), the mean radius");
  const double share = normal_share(p.radius, poly.std_dev, poly.min_radius, poly.max_radius);
  r.require("packing.polydispersity.std_dev", share >= kLeastKeptShare,
            "is too wide for the cut [" + num(poly.min_radius) + ", " + num(poly.max_radius) +
                "] m: only " + num(100.0 * share) + " % of the draws would be kept, at least " +
                num(100.0 * kLeastKeptShare) + " % must be");
}

// The keys of the random_loose lattice: refused with other packing types, else in range.
void validate_loose_lattice(const Rules& r, const PackingInput& p, const Diagnostics& diag) {
  if (p.type != "random_loose") {
    for (const char* key :
         {"packing.lattice_spacing", "packing.velocity_std", "packing.velocity_seed"})
      r.need(key, diag.find(key) == nullptr,
             "is read only with packing.type = \"random_loose\", not with \"" + p.type +
                 "\": remove it",
             {});
    return;
  }
  const double diameter = 2.0 * largest_radius(p);
  if (p.lattice_spacing)
    r.require("packing.lattice_spacing", *p.lattice_spacing > diameter,
              "must be > " + num(diameter) +
                  " m, the largest diameter the radii allow, so that no two particles touch at "
                  "the start");
  r.require("packing.velocity_std", p.velocity_std >= 0, "must be >= 0");
}

}  // namespace

void validate_packing(const Rules& r, const PackingInput& p, const Diagnostics& diag) {
  const PolydispersityInput& poly = p.polydispersity;
  const std::string layers = " for packing.layers = " + std::to_string(p.layers);
  r.one_of("packing.type", p.type, {"fcc", "file", "random_loose"});
  if (p.type == "file") {
    // Reported against packing.type's line when path is missing: that is what asked for it.
    r.need("packing.path", !p.path.empty(), "is required when packing.type = \"file\"",
           "packing.type");
    std::error_code error;
    r.require("packing.path", std::filesystem::is_regular_file(p.path, error),
              "must name an existing packing file");
  }
  r.one_of("packing.orientation", p.orientation, {"z", "x"});
  r.require("packing.orientation", p.orientation == "z" || p.type == "fcc",
            "must be \"z\" unless packing.type = \"fcc\" (it turns the built crystal)");
  r.require("packing.radius", p.radius > 0, "must be > 0");
  r.require("packing.nx", p.nx >= 1, "must be >= 1");
  r.require("packing.ny", p.ny >= 1, "must be >= 1");
  r.require("packing.layers", p.layers >= 2, "must be >= 2");
  r.require("packing.overlap", p.overlap >= 0, "must be >= 0");
  r.require("packing.overlap", p.overlap < p.radius,
            "must be < packing.radius (" + num(p.radius) + ")");
  r.each_in("packing.fixed_layers", p.fixed_layers, -p.layers, p.layers - 1, layers);

  r.one_of("packing.polydispersity.distribution", poly.distribution, {"uniform", "gaussian"});
  r.require("packing.polydispersity.half_width", poly.half_width >= 0, "must be >= 0");
  r.require("packing.polydispersity.half_width", poly.half_width < p.radius,
            "must be < packing.radius (" + num(p.radius) + ")");
  if (gaussian_radii(poly)) validate_gaussian(r, p, diag);
  validate_loose_lattice(r, p, diag);
}

}  // namespace granwave::config_detail
