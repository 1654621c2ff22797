#include "driver/run_case.hpp"

#include <fmt/format.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "config/case_config.hpp"
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "driver/checkpoint.hpp"
#include "driver/interrupt.hpp"
#include "driver/make_stepper.hpp"
#include "driver/run_outputs.hpp"
#include "driver/run_schedule.hpp"

namespace freshflow {
namespace fs = std::filesystem;
namespace {

template <int D>
struct BuiltCase {
  CaseParticles<D> particles;
  std::vector<std::unique_ptr<Probe<D>>> probes;
  RunParams run;  ///< the case's run parameters, with the gravity the geometry runs with
  std::vector<StageHook<D>> step_start_hooks;
};

template <int D>
BuiltCase<D> build_case(const config::CaseConfig& config) {
  auto geometry = config.geometry->build<D>(config::context(config));
  BuiltCase<D> built{std::move(geometry.particles), std::move(geometry.probes), config.run,
                     std::move(geometry.step_start_hooks)};
  built.run.gravity = config.geometry->gravity(config.run.gravity);
  return built;
}

fs::path prepare_directory(const RunOptions& options) {
  fs::path dir = options.out_dir.empty() ? fs::path("runs") / fs::path(options.case_path).stem()
                                         : fs::path(options.out_dir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("--out", fmt::format("'{}' exists and is not a directory", dir.string()));
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    if (!options.overwrite)
      throw InputError(
          "--out", fmt::format("'{}' is not empty; pass --overwrite to replace it", dir.string()));
    fs::remove_all(dir, ec);
    if (ec)
      throw InputError("--out", fmt::format("cannot clear '{}': {}", dir.string(), ec.message()));
  }
  fs::create_directories(dir / "vtk", ec);
  if (ec)
    throw InputError("--out", fmt::format("cannot create '{}': {}", dir.string(), ec.message()));
  return dir;
}

/// `--resume DIR` without a good checkpoint: everything but the saved case and the log goes,
/// and the run starts again from the beginning.
void clear_for_restart(const fs::path& dir) {
  for (const char* name :
       {"timeseries.csv", "particles.pvd", "summary.json", "vtk", "profiles", "checkpoints"})
    fs::remove_all(dir / name);
  fs::create_directories(dir / "vtk");
}

template <int D>
Checkpoint<D> make_checkpoint(const Stepper<D>& solver,
                              const std::vector<std::unique_ptr<Probe<D>>>& probes,
                              RunSummary summary, RunOutputs<D>& out) {
  Checkpoint<D> c{solver.state(), {}, std::move(summary), out.checkpoint_state(), thread_count()};
  for (const auto& probe : probes) {
    io::ByteWriter w;
    probe->save(w);
    c.probes.push_back(w.bytes());
  }
  return c;
}

template <int D>
int run_dimension(const RunOptions& options, io::CaseReader& reader,
                  const config::CaseConfig& config) {
  BuiltCase<D> built = build_case<D>(config);  // geometry errors come before any output
  auto stepper = make_stepper<D>(config, built.run, std::move(built.particles), built.probes);
  Stepper<D>& solver = *stepper;
  for (auto& hook : built.step_start_hooks)
    solver.add_hook(solver.stage_names().front(), HookPoint::Before, std::move(hook));

  const bool resuming = !options.resume_dir.empty();
  std::optional<Checkpoint<D>> checkpoint;
  std::vector<std::string> rejected;
  if (resuming) {
    checkpoint = newest_good_checkpoint<D>(options.resume_dir, solver.particles().size(),
                                           built.probes.size(), rejected);
    if (!checkpoint) clear_for_restart(options.resume_dir);
    if (checkpoint && options.threads == 0) set_thread_count(checkpoint->threads);
  }
  const fs::path dir = resuming ? fs::path(options.resume_dir) : prepare_directory(options);
  RunOutputs<D> out(dir, reader.resolved_text(), options.interactive, config.run.end_time);
  for (const auto& r : rejected) out.log(fmt::format("checkpoint not used: {}", r));
  for (const auto& w : config.warnings) out.log("warning: " + w);
  out.log(fmt::format("freshflow {} | case {} | {}D {} | geometry {}", FRESHFLOW_VERSION,
                      resuming ? (dir / "case.toml").string() : options.case_path, D,
                      config.run.method, config.geometry_kind));
  const auto& p = solver.particles();
  out.log(fmt::format(
      "particles {} (fluid {}, wall {}, dummy wall {}) | spacing {:g} m | dt {}{:g} s | "
      "{} | threads {}",
      p.size(), p.count(ParticleType::Fluid), p.count(ParticleType::Wall),
      p.count(ParticleType::DummyWall), config.run.spacing, solver.adaptive() ? "<= " : "",
      config.run.time_step, solver.describe(), thread_count()));
  if (config.aggregate) {
    std::size_t members = 0;
    for (auto b : p.body) members += (b >= 0);
    out.log(fmt::format("{} | {} clusters of {} elementary particles",
                        config.aggregate->description, p.bodies.size(), members));
  }
  for (const auto& n : config.notes) out.log(n);

  const RunSchedule schedule(config.run, solver.adaptive());
  auto view = [&] {
    return StepView<D>{solver.particles(), solver.time(),          solver.step_index(),
                       solver.time_step(), config.run.end_time,    config.run.spacing,
                       solver.stats(),     solver.wall_reactions()};
  };
  RunSummary summary;
  if (checkpoint) {
    solver.restore(std::move(checkpoint->solver));
    for (std::size_t k = 0; k < built.probes.size(); ++k) {
      io::ByteReader r(checkpoint->probes[k]);
      built.probes[k]->restore(r);
    }
    summary = checkpoint->summary;
    try {
      out.resume(checkpoint->outputs);
    } catch (const std::exception& e) {
      throw InputError("--resume", fmt::format("cannot continue the outputs in '{}': {}",
                                               dir.string(), e.what()));
    }
    out.log(fmt::format("resumed from checkpoint at step {} (t = {:.9g} s)", solver.step_index(),
                        solver.time()));
  } else {
    if (resuming)
      out.log("no good checkpoint: starting again from the beginning with the saved case");
    for (auto& probe : built.probes) probe->start(view());
    out.start(built.probes, solver.particles());
  }

  summary.adaptive_step = solver.adaptive();
  // Warnings of the method and the probes (WCSPH's applicability, thesis (3.34)): logged when
  // they first appear, listed in summary.json with the run's own.
  std::vector<std::string> logged;
  auto current_warnings = [&] {
    auto all = solver.warnings();
    for (const auto& probe : built.probes)
      for (auto& w : probe->warnings()) all.push_back(std::move(w));
    for (const auto& w : all)
      if (std::find(logged.begin(), logged.end(), w) == logged.end()) {
        out.log("warning: " + w);
        logged.push_back(w);
      }
    return all;
  };
  current_warnings();
  const double wall_before = summary.wall_time_s;  // earlier sessions' wall time
  const auto wall_start = std::chrono::steady_clock::now();
  auto wall_time = [&] {
    return wall_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  auto finish = [&](RunEnd end, const std::string& message) {
    summary.wall_time_s = wall_time();
    RunSummary s = summary;
    for (auto& w : current_warnings()) s.warnings.push_back(std::move(w));
    for (const auto& w : config.warnings) s.warnings.push_back(w);  // the case file's, last
    out.finish(s, view(), built.probes, thread_count(), end, message);
  };
  fs::path last_checkpoint;
  auto save_checkpoint = [&] {
    RunSummary saved = summary;
    saved.wall_time_s = wall_time();
    auto c = make_checkpoint(solver, built.probes, std::move(saved), out);
    last_checkpoint = write_checkpoint(dir, c);
    solver.forget_kept_setups();  // as a run resumed from it starts: bit-identical
  };
  InterruptGuard interrupts;
  try {
    auto probes_finished = [&] {
      return std::any_of(built.probes.begin(), built.probes.end(),
                         [](const auto& probe) { return probe->finished(); });
    };
    while (!schedule.done(solver.step_index(), solver.time()) && !probes_finished()) {
      solver.step(schedule.target(solver.time()));
      for (auto& probe : built.probes) probe->after_step(view());
      summary.add(solver.stats());
      out.step(view(), built.probes);
      const long step = solver.step_index();
      const double time = solver.time();
      if (schedule.output_due(step, time)) out.snapshot(time, solver.particles());
      const int signal = InterruptGuard::pending();
      if (schedule.checkpoint_due(step, time) || signal) save_checkpoint();
      if (signal && !schedule.done(step, time)) {
        finish(RunEnd::Interrupted,
               fmt::format("interrupted by {} at step {} (t = {:.9g} s), checkpoint {} written: "
                           "resume with  freshflow run --resume {}",
                           signal_name(signal), step, time, last_checkpoint.filename().string(),
                           dir.string()));
        return interrupt_exit_code(signal);
      }
    }
  } catch (const RunError& e) {
    finish(RunEnd::Failed, e.what());
    const auto kept = checkpoint_files(dir);
    if (!kept.empty())
      out.log(
          fmt::format("the last good checkpoint is {}: freshflow run --resume {} continues from it",
                      kept.back().filename().string(), dir.string()));
    else
      out.log(
          fmt::format("no checkpoint was due before the failure (run.checkpoint_interval = "
                      "{:g} s): freshflow run --resume {} starts again from the beginning",
                      config.run.checkpoint_interval, dir.string()));
    throw;
  }
  finish(RunEnd::Finished, "");
  return kExitOk;
}

/// `--resume DIR` on a run that finished: nothing to do, said so.
bool report_finished(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir / "summary.json", ec)) return false;
  std::ifstream f(dir / "summary.json");
  const auto summary = nlohmann::json::parse(f, nullptr, false);
  if (summary.is_discarded() || summary.value("status", "") != "finished") return false;
  fmt::print(stderr,
             "freshflow: the run in {} has already finished ({} steps, {:.9g} s simulated): "
             "nothing to resume\n",
             dir.string(), summary.value("steps", 0L), summary.value("simulated_time_s", 0.0));
  return true;
}

/// One malloc arena for every thread, for an I-MPS run; called before its first parallel loop.
/// Its step allocates its matrices anew, and with glibc's arena for each thread the memory freed in
/// worker's arena was not taken again: the 3D column of 1e5 fluid particles on 2 threads peaked
/// at 1.45 GB against 1.03 GB with one arena (1.01 GB on one thread), its step 1680 against
/// 1448 ms. WCSPH keeps glibc's default: one arena made its 2D L-flow 6 % slower (7.05 against
/// 6.65 s for 1 s; docs/performance.md, "The step's memory").
void use_one_malloc_arena() {
#ifdef __GLIBC__
  mallopt(M_ARENA_MAX, 1);
#endif
}

}  // namespace

int run_case(const RunOptions& options) {
  set_thread_count(options.threads);
  if (!options.resume_dir.empty()) {
    const fs::path dir(options.resume_dir);
    std::error_code ec;
    if (!fs::is_regular_file(dir / "case.toml", ec))
      throw InputError("--resume",
                       fmt::format("'{}' is not a run directory (no case.toml)", dir.string()));
    if (report_finished(dir)) return kExitOk;
  }
  auto reader = io::CaseReader::from_file(
      options.resume_dir.empty() ? options.case_path
                                 : (fs::path(options.resume_dir) / "case.toml").string());
  for (const auto& assignment : options.overrides) reader.set_override(assignment);
  const auto config = config::read_case(reader);
  if (config.run.method == "imps") use_one_malloc_arena();
  return config.run.dimension == 3 ? run_dimension<3>(options, reader, config)
                                   : run_dimension<2>(options, reader, config);
}

}  // namespace freshflow
