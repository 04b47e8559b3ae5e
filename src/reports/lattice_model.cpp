#include "granwave/reports/lattice_model.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "granwave/contact/registry.hpp"

namespace granwave {
namespace {

// "\"linear\" and \"hertz\"": the normal laws the lattice model can linearise.
std::string elastic_law_list() {
  const std::vector<std::string_view> names = normal_law_names(Linearisation::elastic);
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) list += i + 1 == names.size() ? " and " : ", ";
    list += "\"" + std::string(names[i]) + "\"";
  }
  return list;
}

}  // namespace

double lattice_contact_distance(const Input& in) {
  return 2.0 * in.packing.radius - in.packing.overlap;
}

BravaisLattice lattice_of(const Input& in) {
  const BravaisLattice reference = fcc_square_layers(lattice_contact_distance(in));
  return in.packing.orientation == "x" ? along_crystal_x(reference) : reference;
}

BlochParameters lattice_parameters(const Input& in, bool preload) {
  if (in.packing.type != "fcc")
    throw in.error("packing.type",
                   "lattice needs an \"fcc\" packing, got \"" + in.packing.type + "\"");
  const double a = in.packing.radius, delta = in.packing.overlap;
  const NormalLawEntry* normal = find_normal_law(in.contact.normal);
  if (normal == nullptr || normal->linearisation == Linearisation::none)
    throw in.error("contact.normal", "lattice supports " + elastic_law_list() +
                                         " contacts, got \"" + in.contact.normal + "\"");
  // The law's tangent stiffness and force at the lattice's overlap.
  const StaticContact rest = normal->at_rest(in.contact.parameters, delta);
  BlochParameters p;
  p.kn = rest.stiffness;
  p.preload = preload ? rest.force : 0.0;
  if (!(delta > 0.0) || !(p.kn > 0.0))
    throw in.error("packing.overlap",
                   "lattice needs an overlap > 0 so that the contacts carry stiffness");
  p.kt = tangential_law_for(in.contact.parameters).tangent_stiffness(in.contact.parameters);
  p.mass = in.particles.density * 4.0 / 3.0 * M_PI * a * a * a;
  p.inertia = 0.4 * p.mass * a * a;  // as the engine's particles
  // The contact law's lever arm (a - delta/2, or a with contact.lever_arm = "radius").
  p.lever = a - lever_overlap_share(lever_arm_named(in.contact.lever_arm)) * delta;
  return p;
}

}  // namespace granwave
