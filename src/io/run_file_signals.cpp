// The /signals group of a new run file: the time series RunFileWriter appends to, their
// units, and the dimension scales that let netCDF readers (xarray, h5netcdf) name the axes.
#include <hdf5_hl.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "granwave/io/hdf5_io.hpp"
#include "run_file_layout.hpp"
#include "run_file_writer_impl.hpp"

namespace granwave {
namespace io_detail {

void write_units(hid_t object, const char* units) {
  if (units != nullptr) h5::write_string_attribute(object, "units", units);
}

void write_attribute_units(hid_t object, const char* attribute, const char* units) {
  h5::write_string_attribute(object, std::string(attribute) + "_units", units);
}

namespace {
void attach(hid_t dataset, hid_t scale, unsigned axis) {
  h5::check_status(H5DSattach_scale(dataset, scale, axis), dataset, "attach a dimension scale");
}
}  // namespace

void attach_signal_scales(hid_t signals, hid_t time, hid_t layer_z,
                          const std::vector<hid_t>& layer_fields,
                          const std::vector<hid_t>& global_fields) {
  const hsize_t layers = h5::dataset_dims(layer_z).at(0);
  std::vector<std::int32_t> indices(layers);
  std::iota(indices.begin(), indices.end(), 0);
  h5::Dataset layer = h5::write_dataset<std::int32_t>(signals, "layer", indices, {layers});
  h5::write_string_attribute(layer.get(), "units", "1");
  h5::write_string_attribute(layer.get(), "long_name", "layer index");
  h5::check_status(H5DSset_scale(time, "time"), time, "make 'time' a dimension scale");
  h5::check_status(H5DSset_scale(layer.get(), "layer"), layer.get(),
                   "make 'layer' a dimension scale");
  attach(layer_z, layer.get(), 0);
  for (const hid_t field : layer_fields) {
    attach(field, time, 0);
    // Without layers the fields are 1-D series (create_growing_dataset's row length 0).
    if (h5::dataset_dims(field).size() == 2) {
      attach(field, layer.get(), 1);
      h5::write_string_attribute(field, "coordinates", "layer_z");
    }
  }
  for (const hid_t field : global_fields) attach(field, time, 0);
}

}  // namespace io_detail

namespace {
// Rows per chunk of the time-growing datasets. Every flush rewrites each partly filled chunk
// whole, so chunks are kept small: 1-D series get 8 KiB, [T, L] fields up to 64 rows but
// about 64 KiB (measured: 1 MiB chunks of 2000 layers made each append several times
// slower). 64 KiB also stays well inside HDF5's default 1 MiB per-dataset chunk cache.
constexpr hsize_t kSeriesChunkRows = 1024;
hsize_t field_chunk_rows(std::size_t layers) {
  const hsize_t target = (64 * 1024 / sizeof(double)) / std::max<std::size_t>(layers, 1);
  return std::clamp<hsize_t>(target, 1, 64);
}
}  // namespace

void RunFileWriter::Impl::create_signals() {
  h5::Group signals = h5::open_or_create_group(file.get(), "signals");
  // The field order is part of the layout (append_sample's values are field-major), and
  // HDF5 lists links by name, so the order is kept explicitly.
  h5::write_string_attribute(signals.get(), "layer_fields",
                             io_detail::join_field_names(layout.layer_fields));
  h5::write_string_attribute(signals.get(), "global_fields",
                             io_detail::join_field_names(layout.global_fields));

  time = h5::create_growing_dataset(signals.get(), "time", 0, kSeriesChunkRows);
  io_detail::write_units(time.get(), "s");
  h5::Dataset layer_z =
      h5::write_dataset<double>(signals.get(), "layer_z", layout.layer_z, {layout.layer_z.size()});
  io_detail::write_units(layer_z.get(), "m");

  const std::size_t layers = layout.layer_z.size();
  for (const std::string& name : layout.layer_fields) {
    h5::Dataset dataset =
        h5::create_growing_dataset(signals.get(), name, layers, field_chunk_rows(layers));
    io_detail::write_units(dataset.get(), io_detail::field_units(name, false));
    layer_fields.push_back(std::move(dataset));
  }
  h5::Group global = h5::open_or_create_group(signals.get(), "global");
  for (const std::string& name : layout.global_fields) {
    h5::Dataset dataset = h5::create_growing_dataset(global.get(), name, 0, kSeriesChunkRows);
    io_detail::write_units(dataset.get(), io_detail::field_units(name, true));
    global_fields.push_back(std::move(dataset));
  }
  std::vector<hid_t> layer_ids, global_ids;
  for (const h5::Dataset& d : layer_fields) layer_ids.push_back(d.get());
  for (const h5::Dataset& d : global_fields) global_ids.push_back(d.get());
  io_detail::attach_signal_scales(signals.get(), time.get(), layer_z.get(), layer_ids, global_ids);
}

}  // namespace granwave
