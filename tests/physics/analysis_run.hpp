#pragma once
// An input of inputs/ run in process to a temporary run file, read back and analysed as
// `granwave analyze` does: for the physics tests of the analysis layer.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "granwave/reports/analysis_report.hpp"
#include "granwave/simulation/simulation.hpp"
#include "wave_run.hpp"

namespace granwave::test {

inline RunFileContents run_to_file(const std::string& input, const std::vector<std::string>& sets) {
  static int counter = 0;
  const std::string path =
      (std::filesystem::temp_directory_path() / ("granwave-analysis-" + std::to_string(::getpid()) +
                                                 "-" + std::to_string(counter++) + ".h5"))
          .string();
  std::vector<std::string> all = sets;
  all.push_back("output.progress=false");
  const Input in = load_input(input_path(input), all);
  SerialCommunicator comm;
  Simulation sim(in, comm);
  sim.run(path, {});
  RunFileContents run = read_run_file(path);
  std::filesystem::remove(path);
  return run;
}

inline AnalysisReport run_and_analyze(const std::string& input,
                                      const std::vector<std::string>& sets,
                                      const std::vector<std::string>& analysis_sets = {}) {
  const RunFileContents run = run_to_file(input, sets);
  const std::string path = "run.h5";
  const AnalysisInput settings = load_analysis_settings(run.input_toml, path, analysis_sets);
  return analyze_run(run, path, run_facts(run.input_toml, path), settings);
}

}  // namespace granwave::test
