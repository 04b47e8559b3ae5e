// write_analysis_file: the analysis file beside a run (docs/file-format.md "Analysis
// file"), one group per field and settings, rewritten whole through a staged copy so that
// a crash leaves the previous file, never a half-written one.
#include <cstring>
#include <filesystem>

#include "analysis_groups.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/staged_file.hpp"
#include "granwave/reports/analysis_report.hpp"

namespace granwave {
namespace {

constexpr const char* kLatest = "latest";

// The target of the soft link `name` in `group`; "" when there is none.
std::string soft_link_target(hid_t group, const char* name) {
  if (!h5::has_link(group, name)) return {};
  H5L_info_t info;
  h5::check_status(H5Lget_info(group, name, &info, H5P_DEFAULT), group,
                   "look up " + std::string(name));
  if (info.type != H5L_TYPE_SOFT) return {};
  std::string value(info.u.val_size + 1, '\0');
  h5::check_status(H5Lget_val(group, name, value.data(), value.size(), H5P_DEFAULT), group,
                   "read the link " + std::string(name));
  value.resize(std::strlen(value.c_str()));
  return value;
}

void link_latest(hid_t field_group, const std::string& target) {
  h5::check_status(H5Lcreate_soft(target.c_str(), field_group, kLatest, H5P_DEFAULT, H5P_DEFAULT),
                   field_group, "link latest to " + target);
}

// Copies every analysis of `old_root` into `analysis` except that of `field` and `tag`,
// which is about to be written anew, with the `latest` links of the other fields.
void copy_other_analyses(hid_t old_root, hid_t analysis, const std::string& field,
                         const std::string& tag) {
  if (!h5::has_link(old_root, "analysis")) return;
  const h5::Group old_analysis = h5::open_group(old_root, "analysis");
  for (const std::string& f : h5::link_names(old_analysis.get())) {
    const h5::Group old_field = h5::open_group(old_analysis.get(), f);
    const h5::Group new_field = h5::open_or_create_group(analysis, f);
    for (const std::string& t : h5::link_names(old_field.get())) {
      if (t == kLatest || (f == field && t == tag)) continue;
      h5::check_status(
          H5Ocopy(old_field.get(), t.c_str(), new_field.get(), t.c_str(), H5P_DEFAULT, H5P_DEFAULT),
          old_field.get(), "copy the analysis " + t);
    }
    const std::string latest = soft_link_target(old_field.get(), kLatest);
    if (f != field && !latest.empty()) link_latest(new_field.get(), latest);
  }
}

// The existing file at `path` must be an analysis file; whether it is one of this run.
bool is_analysis_of(const std::string& path, const std::string& run_input) {
  const std::string kind = file_kind_of(path);
  if (kind != file_kind::analysis)
    throw FileKindError(
        path + " is " + describe_file_kind(kind) + "; `granwave analyze` adds to analysis files (" +
        std::string(file_kind::analysis) + ") and will not replace it: choose another --out");
  const h5::ScopedErrorSilence silence;
  const h5::File old = h5::open_file(path, H5F_ACC_RDONLY);
  return h5::has_attribute(old.get(), "input") &&
         h5::read_string_attribute(old.get(), "input") == run_input;
}

}  // namespace

std::string write_analysis_file(const std::string& path, const AnalysisFileHeader& header,
                                const AnalysisReport& report, bool* replaced_other_run) {
  const std::string tag = analysis_tag(report.settings);
  const bool keep = std::filesystem::exists(path) && is_analysis_of(path, header.run_input);
  if (replaced_other_run) *replaced_other_run = std::filesystem::exists(path) && !keep;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  const h5::ScopedErrorSilence silence;
  write_staged_file(path, [&](hid_t root) {
    write_file_kind(root, file_kind::analysis);
    h5::write_string_attribute(root, "granwave_version", header.granwave_version);
    h5::write_string_attribute(root, "run_file", header.run_file);
    h5::write_string_attribute(root, "input", header.run_input);
    h5::write_int_attribute(root, "complete", 0);
    const h5::Group analysis = h5::open_or_create_group(root, "analysis");
    if (keep) {
      const h5::File old = h5::open_file(path, H5F_ACC_RDONLY);
      copy_other_analyses(old.get(), analysis.get(), report.field, tag);
    }
    const h5::Group field = h5::open_or_create_group(analysis.get(), report.field);
    {
      const h5::Group products = h5::open_or_create_group(field.get(), tag);
      analysis_groups::write_products(products.get(), report);
    }
    link_latest(field.get(), tag);
    h5::write_int_attribute(root, "complete", 1);
  });
  return "/analysis/" + report.field + "/" + tag;
}

}  // namespace granwave
