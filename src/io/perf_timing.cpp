#include "perf_timing.hpp"

#include <string>

#include "granwave/io/hdf5_io.hpp"

namespace granwave {

namespace {

h5::Datatype utf8_string_type() {
  h5::Datatype type(H5Tcopy(H5T_C_S1));
  if (!type || H5Tset_size(type.get(), H5T_VARIABLE) < 0 ||
      H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
    h5::throw_error("HDF5", "create a variable-length string type");
  return type;
}

void write_names(hid_t group, const std::vector<PhaseTiming>& rows) {
  std::vector<const char*> names;
  for (const PhaseTiming& r : rows) names.push_back(r.phase.c_str());
  const hsize_t n = names.size();
  const h5::Datatype type = utf8_string_type();
  const h5::Dataspace space(
      h5::check_id(H5Screate_simple(1, &n, nullptr), group, "create the phase dataspace"));
  const h5::Dataset set(h5::check_id(
      H5Dcreate2(group, "phase", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      group, "create dataset 'phase'"));
  h5::check_status(H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, names.data()),
                   group, "write dataset 'phase'");
}

std::vector<std::string> read_names(hid_t group) {
  const h5::Dataset set(
      h5::check_id(H5Dopen2(group, "phase", H5P_DEFAULT), group, "open dataset 'phase'"));
  const std::vector<hsize_t> dims = h5::dataset_dims(set.get());
  std::vector<char*> raw(dims.empty() ? 0 : dims[0], nullptr);
  const h5::Datatype type = utf8_string_type();
  h5::check_status(H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), group,
                   "read dataset 'phase'");
  std::vector<std::string> names;
  for (char* p : raw) {
    names.emplace_back(p != nullptr ? p : "");
    H5free_memory(p);
  }
  return names;
}

}  // namespace

void write_perf_timing(hid_t perf, const std::vector<PhaseTiming>& rows) {
  if (h5::has_link(perf, "timing"))
    h5::check_status(H5Ldelete(perf, "timing", H5P_DEFAULT), perf, "replace /perf/timing");
  const h5::Group group = h5::open_or_create_group(perf, "timing");
  write_names(group.get(), rows);
  const hsize_t n = rows.size();
  auto column = [&](const char* name, double PhaseTiming::*member, const char* units) {
    std::vector<double> values;
    for (const PhaseTiming& r : rows) values.push_back(r.*member);
    const h5::Dataset set = h5::write_dataset<double>(group.get(), name, values, {n});
    h5::write_string_attribute(set.get(), "units", units);
  };
  column("min_seconds", &PhaseTiming::min_seconds, "s");
  column("avg_seconds", &PhaseTiming::avg_seconds, "s");
  column("max_seconds", &PhaseTiming::max_seconds, "s");
  column("percent", &PhaseTiming::percent, "%");
}

std::vector<PhaseTiming> read_perf_timing(hid_t perf) {
  const h5::Group group = h5::open_group(perf, "timing");
  const std::vector<std::string> names = read_names(group.get());
  std::vector<PhaseTiming> rows(names.size());
  auto column = [&](const char* name, double PhaseTiming::*member) {
    const std::vector<double> values = h5::read_dataset<double>(group.get(), name);
    for (std::size_t k = 0; k < rows.size() && k < values.size(); ++k) rows[k].*member = values[k];
  };
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].phase = names[k];
  column("min_seconds", &PhaseTiming::min_seconds);
  column("avg_seconds", &PhaseTiming::avg_seconds);
  column("max_seconds", &PhaseTiming::max_seconds);
  column("percent", &PhaseTiming::percent);
  return rows;
}

}  // namespace granwave
