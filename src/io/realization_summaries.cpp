#include "realization_summaries.hpp"

#include <span>

#include "granwave/io/hdf5_io.hpp"

namespace granwave {

void write_realization_summaries(hid_t parent, const std::vector<RealizationSummary>& all,
                                 bool with_wave) {
  const h5::Group table = h5::open_or_create_group(parent, "realizations");
  auto column = [&](const char* name, auto value) {
    std::vector<double> v;
    for (const RealizationSummary& r : all) v.push_back(static_cast<double>(value(r)));
    h5::write_dataset<double>(table.get(), name, std::span<const double>(v), {v.size()});
  };
  column("index", [](const RealizationSummary& r) { return r.index; });
  column("seed", [](const RealizationSummary& r) { return r.seed; });
  column("relax_converged", [](const RealizationSummary& r) { return r.relax.converged; });
  column("relax_steps", [](const RealizationSummary& r) { return r.relax.steps; });
  column("relax_ekin_epot_ratio", [](const RealizationSummary& r) { return r.relax.ratio; });
  column("epot", [](const RealizationSummary& r) { return r.relax.epot; });
  column("coordination_number",
         [](const RealizationSummary& r) { return r.relax.coordination_number; });
  column("n_contacts", [](const RealizationSummary& r) { return r.relax.n_contacts; });
  if (!with_wave) return;
  column("speed", [](const RealizationSummary& r) { return r.speed; });
  column("clapping", [](const RealizationSummary& r) { return r.clapping; });
}

}  // namespace granwave
