#include "granwave/reports/lattice_model.hpp"

#include <cmath>

#include "granwave/contact/parts.hpp"

namespace granwave {

double lattice_contact_distance(const Input& in) {
  return 2.0 * in.packing.radius - in.packing.overlap;
}

BlochParameters lattice_parameters(const Input& in, bool preload) {
  if (in.packing.type != "fcc")
    throw in.error("packing.type",
                   "lattice needs an \"fcc\" packing, got \"" + in.packing.type + "\"");
  const double a = in.packing.radius, delta = in.packing.overlap;
  BlochParameters p;
  if (in.contact.normal == "linear") {
    p.kn = in.contact.kn;
    p.preload = p.kn * delta;
  } else if (in.contact.normal == "hertz") {
    // Tangent stiffness of k_H delta^(3/2) at the lattice's overlap.
    p.kn = 1.5 * in.contact.kh * std::sqrt(delta);
    p.preload = in.contact.kh * delta * std::sqrt(delta);
  } else {
    throw in.error("contact.normal", "lattice supports \"linear\" and \"hertz\" contacts, got \"" +
                                         in.contact.normal + "\"");
  }
  if (!(delta > 0.0) || !(p.kn > 0.0))
    throw in.error("packing.overlap",
                   "lattice needs an overlap > 0 so that the contacts carry stiffness");
  if (!preload) p.preload = 0.0;
  p.kt = in.contact.kt;
  p.mass = in.particles.density * 4.0 / 3.0 * M_PI * a * a * a;
  p.inertia = 0.4 * p.mass * a * a;  // as the engine's particles
  // The contact law's lever arm (a - delta/2, or a with contact.lever_arm = "radius").
  p.lever = a - lever_overlap_share(lever_arm_named(in.contact.lever_arm)) * delta;
  return p;
}

}  // namespace granwave
