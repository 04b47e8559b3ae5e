#pragma once
// Seeded realizations worked through by groups of ranks, each saved as its own file, for
// the jobs that average over packings (`granwave ensemble`, `granwave modes`). The job's P
// ranks split into P / g groups of g; realization r is done by group r mod (P / g), and a
// realization depends only on its input, so the files do not depend on g. A realization
// whose file exists is not run again: a killed job resumes where it stopped.
#include <functional>
#include <string>
#include <vector>

#include "granwave/config/input.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/io/ensemble_file.hpp"
#include "granwave/io/file_error.hpp"

namespace granwave {

struct RealizationOutcome {
  int ran = 0;      // realizations this rank's group ran
  int skipped = 0;  // ... found finished and skipped
};

// The progress line of a finished realization, printed by its group's rank 0:
// "granwave: realization R of N (seed S) done in W s: C = c, DETAIL; K of M here, elapsed
// E, ETA T" (K of the M realizations of this group; the groups run equal shares side by
// side, so T is the job's ETA to within one realization).
struct RealizationDone {
  RealizationSummary summary;
  std::string detail;
};

struct RealizationWork {
  int count = 1;
  int ranks_per_realization = 1;
  std::string out;  // the job's output file; realization files go to out + ".parts/"
  // On every rank of the group that finds realization r's file at `path`: throws if the
  // file was made from other settings (an InputError naming what to remove).
  std::function<void(int r, const std::string& path)> check_done;
  // Runs realization r collectively on `group`; the group's rank 0 writes `path` (whole
  // or not at all, e.g. with a staged file). Returns what the job's progress line says
  // about it (valid on the group's rank 0).
  std::function<RealizationDone(int r, const std::string& path, Communicator& group)> run;
  // Called on the group's rank 0 after realization r's file is written (tests kill the
  // job here). May be empty.
  std::function<void(int r)> after_realization;
  // Also gets each progress line (on the group's rank 0, e.g. for the log). May be empty.
  std::function<void(const std::string& line)> report;
};

// Collective over `world`; returns once every realization file exists. Throws
// std::invalid_argument if g does not divide world.size() or count < 1.
RealizationOutcome run_realizations(const RealizationWork& work, Communicator& world);

// Creates the folders `path` is to be written in (rank 0 of the job, before the result).
void create_parent_directories(const std::string& path);

// OUT.h5.parts/realization_NNNNN.h5
std::string realization_path(const std::string& out, int index);

// The FileError for a realization file at `part` made by another job (a changed input or
// setting), for check_done: names the first line where the file's stored input
// `stored_toml` and this job's `expected_toml` differ, and what to remove to start afresh.
FileError foreign_realization_error(const std::string& part, const std::string& out,
                                    const std::string& stored_toml,
                                    const std::string& expected_toml);

// The overrides of realization `index`: `overrides`, then packing.polydispersity.seed =
// the seed of `base` (the input with `overrides`) + index.
std::vector<std::string> seeded_overrides(const std::vector<std::string>& overrides,
                                          const Input& base, int index);

}  // namespace granwave
