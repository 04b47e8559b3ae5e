#include "relax_attributes.hpp"

#include "granwave/io/hdf5_io.hpp"
#include "run_file_layout.hpp"

namespace granwave {

void write_relax_attributes(hid_t g, const RelaxRecord& r) {
  h5::write_string_attribute(g, "method", r.method);
  h5::write_int_attribute(g, "converged", r.converged ? 1 : 0);
  h5::write_int64_attribute(g, "steps", r.steps);
  h5::write_double_attribute(g, "time", r.time);
  h5::write_double_attribute(g, "wall_seconds", r.wall_seconds);
  h5::write_double_attribute(g, "ekin_epot_ratio", r.ratio);
  h5::write_double_attribute(g, "ekin", r.ekin);
  h5::write_double_attribute(g, "epot", r.epot);
  h5::write_double_attribute(g, "coordination_number", r.coordination_number);
  h5::write_int64_attribute(g, "n_contacts", r.n_contacts);
  h5::write_double_attribute(g, "force_residual", r.force_residual);
  h5::write_double_attribute(g, "torque_residual", r.torque_residual);
  h5::write_double_attribute(g, "mean_contact_force", r.mean_contact_force);
  h5::write_double_attribute(g, "ekin_epot_target", r.ekin_epot_target);
  h5::write_double_attribute(g, "force_residual_target", r.force_residual_target);
  io_detail::write_attribute_units(g, "mean_contact_force", "N");
  io_detail::write_attribute_units(g, "time", "s");
  io_detail::write_attribute_units(g, "wall_seconds", "s");
  io_detail::write_attribute_units(g, "ekin", "J");
  io_detail::write_attribute_units(g, "epot", "J");
}

RelaxRecord read_relax_attributes(hid_t g) {
  RelaxRecord r;
  r.method = h5::read_string_attribute(g, "method");
  r.converged = h5::read_int64_attribute(g, "converged") != 0;
  r.steps = h5::read_int64_attribute(g, "steps");
  r.time = h5::read_double_attribute(g, "time");
  r.wall_seconds = h5::read_double_attribute(g, "wall_seconds");
  r.ratio = h5::read_double_attribute(g, "ekin_epot_ratio");
  r.ekin = h5::read_double_attribute(g, "ekin");
  r.epot = h5::read_double_attribute(g, "epot");
  r.coordination_number = h5::read_double_attribute(g, "coordination_number");
  r.n_contacts = h5::read_int64_attribute(g, "n_contacts");
  // Files written before the force residual was recorded lack these: 0, as for "none".
  const auto optional = [g](const char* name) {
    return h5::has_attribute(g, name) ? h5::read_double_attribute(g, name) : 0.0;
  };
  r.force_residual = optional("force_residual");
  r.torque_residual = optional("torque_residual");
  r.mean_contact_force = optional("mean_contact_force");
  r.ekin_epot_target = optional("ekin_epot_target");
  r.force_residual_target = optional("force_residual_target");
  return r;
}

}  // namespace granwave
