#include "granwave/reports/wall_pulse_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "granwave/config/input.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/staged_file.hpp"

namespace granwave {
namespace {

std::string opposite(const std::string& wall) {
  if (wall.ends_with("_lower")) return wall.substr(0, wall.size() - 6) + "_upper";
  return wall.substr(0, wall.size() - 6) + "_lower";
}

const std::vector<double>& series(const RunFileContents& run, const std::string& name,
                                  const std::string& origin) {
  const auto it = std::find(run.global_fields.begin(), run.global_fields.end(), name);
  if (it == run.global_fields.end())
    throw InputError(origin, 0, "source.wall",
                     "the run has no signal /signals/global/" + name +
                         " (a wall_cosine run records both walls of the source's axis)");
  return run.global_data[static_cast<std::size_t>(it - run.global_fields.begin())];
}

// The scalar products by name, as JSON and the analysis file give them.
std::vector<std::pair<const char*, double>> named_values(const WallPulse& p) {
  return {{"distance", p.distance},
          {"v_5", p.v_5},
          {"v_10", p.v_10},
          {"v_m", p.v_peak},
          {"v_0", p.v_zero},
          {"damping_ratio", p.damping_ratio},
          {"source_main_frequency", p.source_main_frequency},
          {"receiver_main_frequency", p.receiver_main_frequency}};
}

}  // namespace

WallPulseReport wall_pulse_report(const RunFileContents& run, const std::string& source_wall,
                                  const std::string& origin) {
  WallPulseReport report{source_wall, opposite(source_wall), {}};
  const auto& source = series(run, "wall_" + source_wall + "_stress", origin);
  const auto& receiver = series(run, "wall_" + report.receiver_wall + "_stress", origin);
  const auto& source_z = series(run, "wall_" + source_wall + "_position", origin);
  const auto& receiver_z = series(run, "wall_" + report.receiver_wall + "_position", origin);
  if (run.time.size() < 4)
    throw InputError(origin, 0, "output.interval", "a wall pulse needs at least 4 samples");
  const double interval = run.time[1] - run.time[0];
  report.pulse = analyze_wall_pulse(source, receiver, interval,
                                    std::abs(receiver_z.front() - source_z.front()));
  return report;
}

std::string wall_pulse_summary(const WallPulseReport& r) {
  const WallPulse& p = r.pulse;
  char text[900];
  std::snprintf(text, sizeof text,
                "wall pulse from %s to %s over %.6g m:\n"
                "  speeds [m/s]: v_5 %.5g, v_10 %.5g, v_m %.5g, v_0 %.5g\n"
                "  damping ratio (source peak / receiver peak) %.4g\n"
                "  main frequency: source %.5g Hz, receiver %.5g Hz\n",
                r.source_wall.c_str(), r.receiver_wall.c_str(), p.distance, p.v_5, p.v_10, p.v_peak,
                p.v_zero, p.damping_ratio, p.source_main_frequency, p.receiver_main_frequency);
  return text;
}

JsonObject wall_pulse_json(const WallPulseReport& r, const std::string& analysis_file) {
  const auto arrival = [](const Arrival& a) {
    return JsonObject{{"time_5", a.time_5},
                      {"time_10", a.time_10},
                      {"peak_time", a.peak_time},
                      {"peak_value", a.peak_value},
                      {"zero_time", a.zero_time}};
  };
  JsonObject pulse{{"source_wall", r.source_wall}, {"receiver_wall", r.receiver_wall}};
  for (const auto& [name, value] : named_values(r.pulse)) pulse[name] = value;
  pulse["source"] = arrival(r.pulse.source);
  pulse["receiver"] = arrival(r.pulse.receiver);
  return JsonObject{{"analysis_file", analysis_file}, {"wall_pulse", pulse}};
}

void write_wall_pulse_file(const std::string& path, const std::string& granwave_version,
                           const std::string& run_file, const std::string& run_input,
                           const WallPulseReport& r) {
  const WallPulse& p = r.pulse;
  const h5::ScopedErrorSilence silence;
  write_staged_file(path, [&](hid_t root) {
    write_file_kind(root, file_kind::analysis);
    h5::write_string_attribute(root, "granwave_version", granwave_version);
    h5::write_string_attribute(root, "run_file", run_file);
    h5::write_string_attribute(root, "input", run_input);
    h5::write_int_attribute(root, "complete", 0);
    const h5::Group analysis = h5::open_or_create_group(root, "analysis");
    const h5::Group g = h5::open_or_create_group(analysis.get(), "wall_pulse");
    h5::write_string_attribute(g.get(), "source_wall", r.source_wall);
    h5::write_string_attribute(g.get(), "receiver_wall", r.receiver_wall);
    for (const auto& [name, value] : named_values(p))
      h5::write_double_attribute(g.get(), name, value);
    h5::write_dataset<double>(g.get(), "frequency", p.frequencies, {p.frequencies.size()});
    h5::write_dataset<double>(g.get(), "source_power", p.source_power, {p.source_power.size()});
    h5::write_dataset<double>(g.get(), "receiver_power", p.receiver_power,
                              {p.receiver_power.size()});
    h5::write_int_attribute(root, "complete", 1);
  });
}

}  // namespace granwave
