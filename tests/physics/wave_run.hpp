#pragma once
// Runs an input of inputs/ in process and keeps chosen per-layer signals, for physics
// tests against ../shared/spec/validation.md.
#include <string>
#include <vector>

#include "granwave/analysis/stiffness_tensor.hpp"
#include "granwave/analysis/time_of_flight.hpp"
#include "granwave/config/input.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave::test {

inline std::string input_path(const std::string& name) {
  return std::string(GRANWAVE_SOURCE_DIR) + "/inputs/" + name;
}

struct WaveRecord {
  double interval = 0.0;
  int layers = 0;
  std::vector<double> layer_z;
  std::vector<std::vector<double>> field;  // per layer, the signal over time
  std::vector<double> ekin, epot;          // globals over time
  double first_lobe_speed(int first_layer, int last_layer) const {
    std::vector<double> t, z;
    for (int l = first_layer; l <= last_layer; ++l) {
      const auto arrival = first_lobe_time(field[l], interval);
      if (!arrival) continue;
      t.push_back(*arrival);
      z.push_back(layer_z[l]);
    }
    return fit_line(t, z).slope;
  }
};

inline WaveRecord run_wave(const std::string& input, int field_index,
                           const std::vector<std::string>& overrides = {}) {
  std::vector<std::string> all = overrides;
  all.push_back("output.progress=false");
  Input in = load_input(input_path(input), all);
  SerialCommunicator comm;
  Simulation sim(in, comm);
  sim.prepare();
  WaveRecord out;
  out.interval = in.output.interval;
  out.layers = sim.packing().n_layers;
  out.layer_z = sim.measured_layer_z();
  out.field.resize(out.layers);
  auto keep = [&] {
    const Sample s = sim.sample();
    for (int l = 0; l < out.layers; ++l) out.field[l].push_back(s.layer(field_index, l));
    out.ekin.push_back(s.global(kGlobalEkin));
    out.epot.push_back(s.global(kGlobalEpot));
  };
  keep();
  const auto& ts = sim.time_step();
  for (long s = 1; s <= ts.steps; ++s) {
    const bool record = s % ts.steps_per_sample == 0;
    sim.step(record);
    if (record) keep();
  }
  return out;
}

// Wave energy E_kin + E_pot - E_pot(t=0): its spread over the run relative to its
// initial value (all kinetic, from the pulse).
inline double wave_energy_drift(const WaveRecord& r) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t k = 0; k < r.ekin.size(); ++k) {
    const double e = r.ekin[k] + (r.epot[k] - r.epot[0]);
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  return (hi - lo) / r.ekin[0];
}

// Continuum speeds from the stiffness tensor of the bar's own contact network, made
// periodic along z so that every particle has its 12 contacts.
struct ContinuumSpeeds {
  StiffnessTensor c;
  double p = 0.0, s = 0.0;
};

inline ContinuumSpeeds continuum_speeds(const std::string& input,
                                        const std::vector<std::string>& overrides = {}) {
  std::vector<std::string> all = overrides;
  all.insert(all.end(), {"packing.periodic=[\"x\",\"y\",\"z\"]", "packing.fixed_layers=[]",
                         "output.progress=false"});
  Input in = load_input(input_path(input), all);
  SerialCommunicator comm;
  Simulation sim(in, comm);
  sim.prepare();
  const ContactNetworkRecord net = sim.contact_network();
  const Box& box = sim.packing().box;
  const double volume = box.length(0) * box.length(1) * box.length(2);
  double mass = 0.0;
  for (std::size_t i = 0; i < sim.particles().n_local(); ++i) mass += sim.particles().mass[i];
  const double rho_bulk = mass / volume;
  ContinuumSpeeds out;
  out.c = stiffness_tensor(net.branch, net.kn, net.kt, volume);
  out.p = std::sqrt(out.c(2, 2, 2, 2) / rho_bulk);
  out.s = std::sqrt(out.c(2, 0, 2, 0) / rho_bulk);
  return out;
}

}  // namespace granwave::test
