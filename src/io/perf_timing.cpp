#include "perf_timing.hpp"

#include <array>
#include <string>
#include <utility>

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

void write_names(hid_t group, const char* dataset, const std::vector<const char*>& names) {
  const hsize_t n = names.size();
  const h5::Datatype type = utf8_string_type();
  const std::string what = std::string("dataset '") + dataset + "'";
  const h5::Dataspace space(
      h5::check_id(H5Screate_simple(1, &n, nullptr), group, "create the dataspace of " + what));
  const h5::Dataset set(h5::check_id(
      H5Dcreate2(group, dataset, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      group, "create " + what));
  h5::check_status(H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, names.data()),
                   group, "write " + what);
}

std::vector<std::string> read_names(hid_t group, const char* dataset) {
  const std::string what = std::string("dataset '") + dataset + "'";
  const h5::Dataset set(h5::check_id(H5Dopen2(group, dataset, H5P_DEFAULT), group, "open " + what));
  const std::vector<hsize_t> dims = h5::dataset_dims(set.get());
  std::vector<char*> raw(dims.empty() ? 0 : dims[0], nullptr);
  const h5::Datatype type = utf8_string_type();
  h5::check_status(H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), group,
                   "read " + what);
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
  std::vector<const char*> names;
  for (const PhaseTiming& r : rows) names.push_back(r.phase.c_str());
  write_names(group.get(), "phase", names);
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
  const std::vector<std::string> names = read_names(group.get(), "phase");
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

namespace {
// The counts as attributes, in the order of their names.
constexpr const char* kCountNames[] = {"rebuilds", "general_migrations", "general_halo_rebuilds",
                                       "layer_reductions", "general_layer_reductions"};
std::array<std::int64_t*, 5> counts_of(CommunicationRecord& r) {
  return {&r.rebuilds, &r.general_migrations, &r.general_halos, &r.layer_reductions,
          &r.general_layer_reductions};
}
using TrafficColumn = std::int64_t ExchangeTraffic::*;
constexpr std::pair<const char*, TrafficColumn> kTrafficColumns[] = {
    {"messages_sum", &ExchangeTraffic::messages_sum},
    {"messages_max", &ExchangeTraffic::messages_max},
    {"bytes_sum", &ExchangeTraffic::bytes_sum},
    {"bytes_max", &ExchangeTraffic::bytes_max}};
}  // namespace

void write_perf_communication(hid_t perf, const CommunicationRecord& record) {
  if (h5::has_link(perf, "communication"))
    h5::check_status(H5Ldelete(perf, "communication", H5P_DEFAULT), perf,
                     "replace /perf/communication");
  const h5::Group group = h5::open_or_create_group(perf, "communication");
  CommunicationRecord copy = record;
  const auto counts = counts_of(copy);
  for (std::size_t k = 0; k < counts.size(); ++k)
    h5::write_int64_attribute(group.get(), kCountNames[k], *counts[k]);
  std::vector<const char*> names;
  for (const ExchangeTraffic& t : record.traffic) names.push_back(t.exchange.c_str());
  write_names(group.get(), "exchange", names);
  const hsize_t n = record.traffic.size();
  for (const auto& [name, member] : kTrafficColumns) {
    std::vector<std::int64_t> values;
    for (const ExchangeTraffic& t : record.traffic) values.push_back(t.*member);
    const h5::Dataset set = h5::write_dataset<std::int64_t>(group.get(), name, values, {n});
    h5::write_string_attribute(set.get(), "units", name[0] == 'b' ? "B" : "1");
  }
}

CommunicationRecord read_perf_communication(hid_t perf) {
  const h5::Group group = h5::open_group(perf, "communication");
  CommunicationRecord record;
  const auto counts = counts_of(record);
  for (std::size_t k = 0; k < counts.size(); ++k)
    *counts[k] = h5::read_int64_attribute(group.get(), kCountNames[k]);
  const std::vector<std::string> names = read_names(group.get(), "exchange");
  record.traffic.resize(names.size());
  for (std::size_t k = 0; k < names.size(); ++k) record.traffic[k].exchange = names[k];
  for (const auto& [name, member] : kTrafficColumns) {
    const std::vector<std::int64_t> values = h5::read_dataset<std::int64_t>(group.get(), name);
    for (std::size_t k = 0; k < record.traffic.size() && k < values.size(); ++k)
      record.traffic[k].*member = values[k];
  }
  return record;
}

}  // namespace granwave
