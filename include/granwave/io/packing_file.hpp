#pragma once
// Packing files: a relaxed (or any) state saved once and loaded by many runs
// (`packing.type = "file"`, `packing.path = "..."`). Layout (docs/file-format.md):
//   /            attributes granwave_version, input (TOML), kind = "granwave_packing",
//                format_version, complete (1 once the file is whole)
//   /packing     attributes n_layers, layer_spacing, box_lo [3], box_hi [3], periodic [3]
//                (0/1 per axis); dataset layer_z [L] (nominal layer heights)
//   /packing/state   the particle and contact-list arrays of /checkpoint (see
//                granwave/io/checkpoint.hpp): id, layer, fixed, radius, mass, ..., position,
//                velocity, angular_velocity, ..., owner_id, partner_id, shift, touching,
//                history, attribute history_size. Particles in id order.
//   /relax       attributes of how the state was reached (RelaxRecord)
// The file is written under a temporary name and renamed into place, so a crash never
// leaves a file at `path` that looks complete but is not.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "granwave/io/checkpoint.hpp"
#include "granwave/io/run_file.hpp"

namespace granwave {

// How a packing came to rest; written to packing files and to /relax of run files.
struct RelaxRecord {
  std::string method = "none";  // "none" | "damped" | "fire"
  bool converged = true;
  std::int64_t steps = 0;  // integrator steps spent relaxing
  double time = 0.0;       // simulated time spent relaxing [s]
  double wall_seconds = 0.0;
  double ratio = 0.0;  // E_kin / E_pot at the end
  double ekin = 0.0, epot = 0.0;
  double coordination_number = 0.0;  // mobile particles, at the end of the relaxation
  std::int64_t n_contacts = 0;
  // The force residual at the end (granwave/integrate/force_residual.hpp): max of the force
  // and torque parts, the torque part alone, and the mean normal contact force [N].
  double force_residual = 0.0, torque_residual = 0.0, mean_contact_force = 0.0;
  // The criteria: relax.ekin_epot_ratio and relax.force_residual (0: not a criterion).
  double ekin_epot_target = 0.0, force_residual_target = 0.0;
};

struct PackingFileRecord {
  std::string granwave_version;
  std::string input_toml;
  int n_layers = 0;
  double layer_spacing = 0.0;
  std::array<double, 3> box_lo{}, box_hi{};
  std::array<bool, 3> periodic{};
  std::vector<double> layer_z;
  RelaxRecord relax;
  CheckpointRecord state;  // its step, time and counters are not stored
};

// Throws std::runtime_error naming the file on failure (nothing is left at `path`).
void write_packing_file(const std::string& path, const PackingFileRecord& record);
// Throws std::runtime_error naming the file if it is not a complete packing file.
PackingFileRecord read_packing_file(const std::string& path);
// The same without the state's arrays (each rank reads its share of them:
// granwave/io/state_share.hpp); the bar's frame is checked, the particles are not.
PackingFileRecord read_packing_header(const std::string& path);
// The box and layers a packing file's state is placed in (validate_placement).
struct PlacementFrame;
PlacementFrame packing_frame(const PackingFileRecord& record);

// /relax attributes of an open run file.
void write_relax_record(RunFileWriter& writer, const RelaxRecord& relax);
// The /relax attributes of a run file, if it has them.
bool read_relax_record(const std::string& run_file, RelaxRecord& relax);

}  // namespace granwave
