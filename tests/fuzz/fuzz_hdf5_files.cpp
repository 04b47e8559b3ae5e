// libFuzzer target: granwave's HDF5 readers on damaged copies of valid files, structure-aware
// (hdf5_mutator.hpp). The last byte (FuzzedDataProvider takes numbers from the end)
// picks the reader, as a command uses it:
//   0  a packing file, as `packing.type = "file"` loads it (read, validate, build the bar),
//   1  a run file, as `granwave analyze` reads and analyses it,
//   2  a run file with a checkpoint, as `granwave run --resume` reads and checks it.
// The templates are GRANWAVE_FUZZ_FILES/packing.h5 and run.h5 (tests/fuzz/files, made
// by scripts/fuzz.sh --remake-templates). Expected outcomes are the errors the drivers turn into a
// clean exit: FileError, InputError, FileKindError, and the HDF5 layer's std::runtime_error for an
// object it cannot open or read. Anything else escapes to libFuzzer as a finding.
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <typeinfo>

#include "granwave/config/input.hpp"
#include "granwave/io/checkpoint.hpp"
#include "granwave/io/file_error.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/packing_file.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/io/state_validation.hpp"
#include "granwave/reports/analysis_report.hpp"
#include "granwave/simulation/packing_state.hpp"
#include "hdf5_mutator.hpp"

namespace {

using namespace granwave;

struct Template {
  std::string path;
  std::string bytes;
  fuzz::FileObjects objects;
};

Template load_template(const std::string& name) {
  const char* dir = std::getenv("GRANWAVE_FUZZ_FILES");
  if (!dir) {
    std::fprintf(stderr, "fuzz_hdf5_files: set GRANWAVE_FUZZ_FILES (scripts/fuzz.sh does)\n");
    std::abort();
  }
  const std::string path = std::string(dir) + "/" + name;
  std::ifstream in(path, std::ios::binary);
  Template t{path, std::string(std::istreambuf_iterator<char>(in), {}), {}};
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (t.bytes.empty() || file < 0) {
    std::fprintf(stderr, "fuzz_hdf5_files: cannot read %s\n", path.c_str());
    std::abort();
  }
  t.objects = fuzz::list_objects(file);
  H5Fclose(file);
  return t;
}

// The bar's layer count of the undamaged run file (its particles' highest layer + 1).
int layer_count(const Template& t) {
  const RunFileContents run = read_run_file(t.path);
  int highest = 0;
  for (const std::int32_t layer : run.packing.layer) highest = std::max<int>(highest, layer);
  return highest + 1;
}

// The template, damaged, as the file at `path`: written out, then changed in place through
// HDF5's core driver (in memory, written back once on close).
void write_damaged(const Template& t, const std::string& path, FuzzedDataProvider& fuzz) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << t.bytes;
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 1 << 20, 1);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl);
  H5Pclose(fapl);
  if (file < 0) std::abort();  // the undamaged template always opens
  fuzz::damage_file(file, t.objects, fuzz);
  H5Fclose(file);
}

void load_packing(const std::string& path) {
  const PackingFileRecord record = read_packing_file(path);
  const Packing packing = packing_from_file(record);
  const ContactList contacts = contacts_from_state(record.state);
  (void)packing, (void)contacts;
}

void analyze(const std::string& path) {
  require_file_kind(path, file_kind::run, "`granwave analyze`");
  const RunFileContents run = read_run_file(path);
  const AnalysisInput settings = load_analysis_settings(run.input_toml, path, {});
  analyze_run(run, path, run_facts(run.input_toml, path), settings);
}

void resume(const std::string& path, int n_layers) {
  require_file_kind(path, file_kind::run, "`granwave run --resume`");
  if (!has_checkpoint(path)) return;
  const RunFileContents stored = read_run_file(path);
  trajectory_differences(stored.input_toml, stored.input_toml);
  const CheckpointRecord saved = read_checkpoint(path);
  check_checkpoint_against_run(saved, stored, path, n_layers);
  const ParticleStore particles = particles_from_state(saved);
  const ContactList contacts = contacts_from_state(saved);
  (void)particles, (void)contacts;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Template packing = load_template("packing.h5");
  static const Template run = load_template("run.h5");
  // --resume checks the checkpoint against the input's layer count: the template's.
  static const int run_layers = layer_count(run);
  static const std::string path = "/dev/shm/granwave-fuzz-" + std::to_string(getpid()) + ".h5";
  FuzzedDataProvider fuzz(data, size);
  const int reader = fuzz.ConsumeIntegralInRange(0, 2);
  write_damaged(reader == 0 ? packing : run, path, fuzz);
  try {
    if (reader == 0) load_packing(path);
    if (reader == 1) analyze(path);
    if (reader == 2) resume(path, run_layers);
  } catch (const FileError&) {
  } catch (const InputError&) {
  } catch (const FileKindError&) {
  } catch (const std::runtime_error& e) {
    if (typeid(e) != typeid(std::runtime_error)) throw;  // only the HDF5 layer's own
  }
  return 0;
}
