// `freshflow pump`: the analytical pumping models for a whole line (docs/pumping_models.md).

#include <fmt/core.h>
#include <fmt/os.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/errors.hpp"
#include "mixture/slump_correlations.hpp"
#include "pumping/flow_rate_units.hpp"
#include "pumping/pump_inputs.hpp"
#include "pumping/pump_models.hpp"
#include "pumping/pump_report.hpp"

namespace freshflow::app {
namespace {

using pumping::pump_json;
using pumping::pump_table;
using pumping::PumpInputs;
using pumping::RheologySource;
using pumping::sweep_csv;
using pumping::sweep_json;
namespace flags = pumping::flags;

struct PumpOptions {
  PumpInputs in;
  std::string flow_rate_text;
  double slump_cm = 0.0;
  double slump_flow_mm = 0.0;
  double t500_s = 0.0;
  double layer_viscosity = 0.0;
  double layer_yield_stress = 0.0;
  double layer_thickness = 0.0;
  std::string sweep;
  std::string csv_path;
  std::string plot_path;
  bool json = false;
  CLI::Option* plastic_viscosity = nullptr;
  CLI::Option* yield_stress = nullptr;
  CLI::Option* slump = nullptr;
  CLI::Option* slump_flow = nullptr;
  CLI::Option* t500 = nullptr;
  CLI::Option* flow_rate = nullptr;
  CLI::Option* layer_viscosity_opt = nullptr;
  CLI::Option* layer_yield_stress_opt = nullptr;
  CLI::Option* layer_thickness_opt = nullptr;
};

// Bingham constants: measured (--yield-stress, --plastic-viscosity) or from a consistency test
// ((2.2) Murata from --slump, (2.3)/(2.4) Sedran & de Larrard from --slump-flow and --t500).
RheologySource resolve_rheology(PumpOptions& o) {
  RheologySource src;
  if (o.slump->count() && o.slump_flow->count()) {
    throw InputError("--slump", "give --slump or --slump-flow, not both");
  }
  if (o.yield_stress->count()) {
    if (o.slump->count() || o.slump_flow->count()) {
      throw InputError(flags::kYieldStress, "give --yield-stress or a slump test, not both");
    }
    src.yield_stress = "measured (--yield-stress)";
  } else if (o.slump->count()) {
    if (!mixture::murata_in_range(o.slump_cm)) {
      throw InputError("--slump",
                       fmt::format("{} cm is outside Murata's range 12.5-26 cm (2.2)", o.slump_cm));
    }
    o.in.yield_stress = mixture::murata_yield_stress(o.slump_cm);
    src.yield_stress = "Murata (2.2) from --slump";
  } else if (o.slump_flow->count()) {
    if (!mixture::sedran_in_range(o.slump_flow_mm)) {
      throw InputError("--slump-flow",
                       fmt::format("{} mm is outside Sedran & de Larrard's range 500-808 mm (2.3)",
                                   o.slump_flow_mm));
    }
    if (!(o.in.density > 0.0)) throw InputError(flags::kDensity, "is required, positive (kg/m3)");
    o.in.yield_stress = mixture::sedran_yield_stress(o.slump_flow_mm, o.in.density);
    src.yield_stress = "Sedran & de Larrard (2.3) from --slump-flow";
  } else {
    throw InputError(flags::kYieldStress, "is required (Pa), or --slump (cm) or --slump-flow (mm)");
  }
  if (o.plastic_viscosity->count()) {
    src.plastic_viscosity = "measured (--plastic-viscosity)";
  } else if (o.slump_flow->count() && o.t500->count()) {
    o.in.plastic_viscosity =
        mixture::sedran_plastic_viscosity(o.slump_flow_mm, o.t500_s, o.in.density);
    if (!(o.in.plastic_viscosity > 0.0)) {
      throw InputError("--t500", fmt::format("(2.4) gives a non-positive viscosity {:.4g} Pa s",
                                             o.in.plastic_viscosity));
    }
    src.plastic_viscosity = "Sedran & de Larrard (2.4) from --slump-flow and --t500";
  } else {
    throw InputError(flags::kPlasticViscosity,
                     "is required (Pa s), or --slump-flow (mm) with --t500 (s)");
  }
  return src;
}

// "QMIN:QMAX:N", each flow rate with an optional unit.
std::vector<double> parse_sweep(const std::string& text) {
  const auto last = text.rfind(':');
  const auto first = text.find(':');
  if (first == std::string::npos || first == last) {
    throw InputError("--sweep", fmt::format("\"{}\" is not QMIN:QMAX:N", text));
  }
  const double qmin = pumping::parse_flow_rate(text.substr(0, first), "--sweep");
  const double qmax = pumping::parse_flow_rate(text.substr(first + 1, last - first - 1), "--sweep");
  int n = 0;
  try {
    std::size_t used = 0;
    n = std::stoi(text.substr(last + 1), &used);
    if (used != text.size() - last - 1) n = 0;
  } catch (const std::exception&) {
    n = 0;
  }
  if (n < 2) throw InputError("--sweep", fmt::format("N in \"{}\" must be an integer >= 2", text));
  if (!(qmin > 0.0)) throw InputError("--sweep", "QMIN must be positive");
  if (!(qmax > qmin)) throw InputError("--sweep", "QMAX must be greater than QMIN");
  std::vector<double> q(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) q[static_cast<std::size_t>(i)] = qmin + (qmax - qmin) * i / (n - 1);
  return q;
}

void write_text_file(const std::string& path, const std::string& text, const char* flag) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw InputError(flag, fmt::format("cannot write \"{}\"", path));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok)
    throw RunError(fmt::format("{}: writing \"{}\" failed", flag, path));
}

// gnuplot on PATH, or empty.
std::string find_gnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate =
        std::filesystem::path(dirs.substr(start, end - start)) / "gnuplot";
    if (!candidate.parent_path().empty() && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate.string();
    }
    start = end + 1;
  }
  return {};
}

// P-Q curves (kPa against m3/h) by gnuplot as a subprocess, reading the sweep's CSV.
void plot_sweep(const std::string& csv_path, const std::string& csv,
                const std::vector<pumping::NamedResult>& models, const std::string& png) {
  const std::string gnuplot = find_gnuplot();
  if (gnuplot.empty()) {
    throw RunError(
        "--plot: gnuplot is not on PATH; install it (Debian: apt-get install gnuplot-nox) or "
        "drop --plot and plot the CSV yourself");
  }
  std::string data = csv_path;
  bool temporary = false;
  if (data.empty()) {
    data = (std::filesystem::temp_directory_path() /
            fmt::format("freshflow_sweep_{}.csv", static_cast<long>(::getpid())))
               .string();
    write_text_file(data, csv, "--plot");
    temporary = true;
  }
  std::string script =
      "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) { set terminal pngcairo size 900,600 } "
      "else { set terminal png size 900,600 }\n";
  script += fmt::format("set output '{}'\n", png);
  script +=
      "set datafile separator ','\nset key top left noenhanced\nset grid\nset logscale y\n"
      "set xlabel 'flow rate Q (m3/h)'\nset ylabel 'pumping pressure P (kPa)'\n"
      "set title 'freshflow pump: P-Q'\nplot ";
  for (std::size_t i = 0; i < models.size(); ++i) {
    script += fmt::format("{}'{}' every ::1 using 2:(${}/1000) with linespoints title '{}'",
                          i == 0 ? "" : ", ", data, i + 3, models[i].name);
  }
  script += "\n";
  std::FILE* pipe = ::popen(("'" + gnuplot + "' 1>&2").c_str(), "w");
  if (pipe == nullptr) throw RunError("--plot: could not start gnuplot");
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = ::pclose(pipe);
  if (temporary) std::filesystem::remove(data);
  if (status != 0) throw RunError(fmt::format("--plot: gnuplot failed writing \"{}\"", png));
}

int run_pump(PumpOptions& o) {
  const RheologySource src = resolve_rheology(o);
  if (o.layer_viscosity_opt->count()) o.in.layer_viscosity = o.layer_viscosity;
  if (o.layer_yield_stress_opt->count()) o.in.layer_yield_stress = o.layer_yield_stress;
  if (o.layer_thickness_opt->count()) o.in.layer_thickness = o.layer_thickness;
  if (!o.plot_path.empty() && o.sweep.empty()) throw InputError("--plot", "needs --sweep");
  if (!o.csv_path.empty() && o.sweep.empty()) throw InputError("--csv", "needs --sweep");

  if (!o.sweep.empty()) {
    const std::vector<double> rates = parse_sweep(o.sweep);
    if (o.flow_rate->count()) throw InputError(flags::kFlowRate, "give --flow-rate or --sweep");
    pumping::validate(o.in, false);
    std::vector<std::vector<pumping::NamedResult>> rows;
    rows.reserve(rates.size());
    for (double q : rates) rows.push_back(pumping::evaluate_pump_models(o.in, q));
    const std::string csv = sweep_csv(rates, rows);
    if (!o.csv_path.empty()) write_text_file(o.csv_path, csv, "--csv");
    if (!o.plot_path.empty()) plot_sweep(o.csv_path, csv, rows.front(), o.plot_path);
    if (o.json) {
      fmt::print("{}\n", sweep_json(o.in, src, rates, rows).dump(2));
    } else if (o.csv_path.empty()) {
      fmt::print("{}", csv);
    }
    return kExitOk;
  }

  if (!o.flow_rate->count()) {
    throw InputError(flags::kFlowRate, "is required (m3/s, or with a unit: 30m3/h), or --sweep");
  }
  o.in.flow_rate = pumping::parse_flow_rate(o.flow_rate_text, flags::kFlowRate);
  pumping::validate(o.in, true);
  const auto results = pumping::evaluate_pump_models(o.in, o.in.flow_rate);
  if (o.json) {
    fmt::print("{}\n", pump_json(o.in, src, results).dump(2));
  } else {
    fmt::print("{}", pump_table(o.in, src, results));
  }
  return kExitOk;
}

}  // namespace

Command add_pump_command(CLI::App& root) {
  auto o = std::make_shared<PumpOptions>();
  CLI::App* cmd = root.add_subcommand(
      "pump", "Pumping pressure of a whole line from the analytical models (SI units)");
  cmd->add_option(flags::kDensity, o->in.density, "Concrete density rho (kg/m3)")->required();
  o->plastic_viscosity = cmd->add_option(flags::kPlasticViscosity, o->in.plastic_viscosity,
                                         "Bulk plastic viscosity mu_b (Pa s)");
  o->yield_stress =
      cmd->add_option(flags::kYieldStress, o->in.yield_stress, "Bulk yield stress tau_b (Pa)");
  o->slump = cmd->add_option("--slump", o->slump_cm,
                             "Slump (cm), instead of --yield-stress: Murata (2.2), 12.5-26 cm");
  o->slump_flow = cmd->add_option(
      "--slump-flow", o->slump_flow_mm,
      "Slump flow (mm), instead of --yield-stress: Sedran & de Larrard (2.3), 500-808 mm");
  o->t500 = cmd->add_option("--t500", o->t500_s,
                            "T500 (s) with --slump-flow, instead of --plastic-viscosity: (2.4)");
  cmd->add_option(flags::kViscousConstant, o->in.viscous_constant,
                  "Slip-layer viscous constant eta_L (Pa s/m), (5.1)")
      ->required();
  cmd->add_option(flags::kSlipYieldStress, o->in.slip_yield_stress,
                  "Slip-layer yield stress tau_L0 (Pa), (5.1)")
      ->required();
  cmd->add_option(flags::kDiameter, o->in.diameter, "Pipe inner diameter D (m)")->required();
  cmd->add_option(flags::kLength, o->in.length, "Line length L (m); friction acts over all of it")
      ->required();
  cmd->add_option(flags::kRise, o->in.rise,
                  "Height gain H (m), adds rho g H; negative for a descending line (default 0)");
  o->flow_rate =
      cmd->add_option(flags::kFlowRate, o->flow_rate_text,
                      "Flow rate Q: m3/s, or with a unit (30m3/h, 25L/s, 300L/min, 1500cm3/s)");
  o->layer_viscosity_opt =
      cmd->add_option(flags::kLayerViscosity, o->layer_viscosity,
                      "Lubrication-layer plastic viscosity mu_ll (Pa s): Kwon");
  o->layer_yield_stress_opt = cmd->add_option(flags::kLayerYieldStress, o->layer_yield_stress,
                                              "Lubrication-layer yield stress tau_ll (Pa): Kwon");
  o->layer_thickness_opt =
      cmd->add_option(flags::kLayerThickness, o->layer_thickness,
                      "Slip/lubrication-layer thickness (m): thesis (5.5) and Kwon (default 0)");
  cmd->add_flag("--json", o->json, "Print one JSON object and nothing else");
  cmd->add_option("--sweep", o->sweep,
                  "QMIN:QMAX:N: a P-Q table of N flow rates as CSV (units as --flow-rate)");
  cmd->add_option("--csv", o->csv_path, "With --sweep: write the CSV to this file");
  cmd->add_option("--plot", o->plot_path, "With --sweep: plot P-Q to this PNG (needs gnuplot)");
  return Command{cmd, [o] { return run_pump(*o); }};
}

}  // namespace freshflow::app
