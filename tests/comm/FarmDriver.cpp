// A deterministic pseudo-Newton sequence over DamagePoints in an MpiFarm, for the MPI tests:
// load steps of trial evaluations, rejected trials with rollback, step cuts on non-converged
// points, forced migrations, checkpoint and restart. Rank 0 writes the curve (one row per
// converged step, in hexadecimal floats so that equality means equal bits) and the final
// per-gp responses; a run that ends otherwise exits non-zero with the reason on stderr.
// Just over 250 lines: one program, its options and its loop.
#include "comm/MpiFarm.hpp"
#include "tests/comm/DamagePoint.hpp"

#include <CLI/CLI.hpp>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

namespace {

using csm::comm::testing::DamagePoint;
using csm::comm::testing::DamageSettings;
using csm::comm::testing::FailureMode;
using Farm = csm::comm::MpiFarm<DamagePoint>;

/// The command line of the driver.
struct DriverOptions {
  std::size_t gps = 24;
  std::int64_t steps = 8;
  std::string out, checkpoint, restart;
  std::int64_t checkpoint_at = -1;
  bool rotate = false;  ///< move every gp to the next rank after each step
  double threshold = 1e9;
  double watchdog_s = 60.0;
  double cost_s = 0.0;
  std::string failure = "none";
  std::size_t failure_gp = 0;
  double failure_level = 0.0;
  double idle_s = 0.0;        ///< the master idles this long at the end, the workers waiting
  double max_idle_cpu = 0.5;  ///< CPU seconds a waiting worker may spend in that time
};

/// The loading state the "macro side" keeps and checkpoints.
struct Loading {
  double lambda = 0.0;
  double increment = 1.5e-3;
  std::int64_t step = 0;
  std::vector<double> curve;  ///< rows of kCurveColumns
};
constexpr std::size_t kCurveColumns = 6;

/// Each gp's loading direction: gps 8..11 form a "band" loaded in shear, the rest compressed.
csm::macro::Tensor2 trial_gradient(std::size_t gp, double lambda) {
  const bool band = gp >= 8 && gp < 12;
  csm::macro::Tensor2 G;
  G << -1.0 - 0.01 * double(gp % 5), band ? 0.8 : 0.1, band ? 0.8 : 0.1, 0.3;
  return csm::macro::Tensor2::Identity() + lambda * G;
}

std::vector<csm::macro::Tensor2> trials(std::size_t n, double lambda) {
  std::vector<csm::macro::Tensor2> F(n);
  for (std::size_t gp = 0; gp < n; ++gp) F[gp] = trial_gradient(gp, lambda);
  return F;
}

DamageSettings settings_for(const DriverOptions& o, std::size_t gp) {
  DamageSettings s;
  s.grains = 2 + gp % 4;
  s.cost_s = (gp >= 8 && gp < 12 ? 4.0 : 1.0) * o.cost_s;  // the band costs more
  if (gp == o.failure_gp) {
    s.failure = o.failure == "raise"           ? FailureMode::raise
                : o.failure == "not-converged" ? FailureMode::not_converged
                : o.failure == "hang"          ? FailureMode::hang
                                               : FailureMode::none;
    s.failure_level = o.failure_level;
  }
  return s;
}

/// Three trial iterations towards the step's target; false if a point did not converge.
bool newton_step(Farm& farm, std::size_t n, const Loading& load) {
  std::vector<csm::macro::PointResponse> out;
  for (int it = 1; it <= 3; ++it) {
    farm.evaluate(trials(n, load.lambda + load.increment * it / 3.0), it == 1, out);
    for (const auto& r : out)
      if (!r.ok) return false;
  }
  return true;
}

void append_curve_row(Farm& farm, std::size_t n, Loading& load) {
  std::vector<csm::macro::PointResponse> out;
  farm.evaluate(trials(n, load.lambda), false, out);
  farm.rollback();
  double p11 = 0, p22 = 0, p12 = 0, damage = 0;
  for (const auto& r : out) {  // summed in gp order: the same bits on any rank count
    p11 += r.piola(0, 0);
    p22 += r.piola(1, 1);
    p12 += r.piola(0, 1);
    damage += r.stats.void_ratio;
  }
  load.curve.insert(load.curve.end(),
                    {double(load.step), load.lambda, p11, p22, p12, damage / double(n)});
}

std::vector<int> rotated(const std::vector<int>& owner, int ranks) {
  std::vector<int> next(owner.size());
  for (std::size_t gp = 0; gp < owner.size(); ++gp) next[gp] = (owner[gp] + 1) % ranks;
  return next;
}

csm::comm::MacroSection macro_of(const Loading& load) {
  csm::comm::MacroSection macro;
  macro.reals["lambda"] = {load.lambda};
  macro.reals["increment"] = {load.increment};
  macro.reals["curve"] = load.curve;
  macro.ints["step"] = {load.step};
  return macro;
}

Loading loading_of(const csm::comm::MacroSection& macro) {
  Loading load;
  load.lambda = macro.reals.at("lambda").at(0);
  load.increment = macro.reals.at("increment").at(0);
  load.curve = macro.reals.at("curve");
  load.step = macro.ints.at("step").at(0);
  return load;
}

void write_results(const DriverOptions& o, Farm& farm, const Loading& load) {
  std::vector<csm::macro::PointResponse> out;
  farm.evaluate(trials(o.gps, load.lambda), true, out);
  farm.rollback();
  std::FILE* file = std::fopen(o.out.c_str(), "w");
  if (!file) throw std::runtime_error("cannot write " + o.out);
  for (std::size_t row = 0; row < load.curve.size() / kCurveColumns; ++row) {
    std::fprintf(file, "curve");
    for (std::size_t c = 0; c < kCurveColumns; ++c)
      std::fprintf(file, " %a", load.curve[row * kCurveColumns + c]);
    std::fprintf(file, "\n");
  }
  for (std::size_t gp = 0; gp < o.gps; ++gp) {
    std::fprintf(file, "gp %zu", gp);
    for (int i = 0; i < 4; ++i) std::fprintf(file, " %a", out[gp].cauchy.data()[i]);
    for (int i = 0; i < 16; ++i) std::fprintf(file, " %a", out[gp].tangent.data()[i]);
    std::fprintf(file, " %a %lld\n", out[gp].stats.void_ratio,
                 static_cast<long long>(out[gp].stats.broken_bonds));
  }
  std::fclose(file);
}

/// The master's load stepping: cut on non-convergence, reject a trial every third step.
void drive(const DriverOptions& o, Farm& farm, Loading load, const std::string& scene) {
  const int ranks = csm::comm::size_of(MPI_COMM_WORLD);
  while (load.step < o.steps) {
    farm.set_load_step(load.step + 1);
    if ((load.step + 1) % 3 == 0) {  // a rejected trial far ahead: must leave no trace
      std::vector<csm::macro::PointResponse> out;
      farm.evaluate(trials(o.gps, load.lambda + 3.0 * load.increment), false, out);
      farm.rollback();
    }
    if (!newton_step(farm, o.gps, load)) {
      farm.rollback();
      load.increment *= 0.5;
      std::cerr << "step " << load.step + 1 << " cut to increment " << load.increment << "\n";
      continue;
    }
    farm.commit();
    load.lambda += load.increment;
    ++load.step;
    append_curve_row(farm, o.gps, load);
    if (o.rotate && ranks > 1)
      std::cerr << "migrated " << farm.migrate(rotated(farm.owners(), ranks)) << " gps\n";
    if (load.step == o.checkpoint_at)
      farm.write_checkpoint(o.checkpoint, {scene, "test"}, macro_of(load));
  }
  write_results(o, farm, load);
}

/// CPU time (user + system) of this process so far.
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

/// Fails (status 1) if some worker spent more than max_idle_cpu of CPU while the master idled
/// idle_s: a worker spinning in its wait for commands would spend about all of it.
int check_idle_cost(const DriverOptions& o, double worker_cpu) {
  double largest = 0.0;
  csm::comm::check_mpi(MPI_Reduce(&worker_cpu, &largest, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD),
                       "MPI_Reduce");
  if (csm::comm::rank_of(MPI_COMM_WORLD) != 0) return 0;
  std::cerr << "largest worker CPU time " << largest << " s over a run with " << o.idle_s
            << " s of master idling\n";
  if (largest <= o.max_idle_cpu) return 0;
  std::cerr << "farm driver: a waiting worker used " << largest << " s of CPU (limit "
            << o.max_idle_cpu << ")\n";
  return 1;
}

int run(const DriverOptions& o) {
  const std::string scene = "farm driver: gps " + std::to_string(o.gps);
  csm::comm::FarmSettings settings;
  settings.rebalance_threshold = o.threshold;
  settings.watchdog_s = o.watchdog_s;
  settings.log = &std::cerr;
  std::unique_ptr<csm::comm::CheckpointReader> reader;
  if (!o.restart.empty())
    reader = std::make_unique<csm::comm::CheckpointReader>(MPI_COMM_WORLD, o.restart, o.gps);
  auto make = [&](std::size_t gp) {
    return reader ? DamagePoint::unflatten(reader->state(gp))
                  : DamagePoint(gp, settings_for(o, gp));
  };
  Farm farm(MPI_COMM_WORLD, o.gps, make, settings);
  const Loading start = reader ? loading_of(reader->macro()) : Loading{};
  reader.reset();  // a collective close, while every rank is still here
  const double cpu_start = cpu_seconds();
  if (!farm.is_master()) {
    farm.serve();
    return o.idle_s > 0.0 ? check_idle_cost(o, cpu_seconds() - cpu_start) : 0;
  }
  drive(o, farm, start, scene);
  std::cerr << "farm traffic: " << farm.traffic().bytes_per_gp()
            << " bytes per remote gp evaluation, " << farm.rebalance_count() << " rebalances\n";
  std::this_thread::sleep_for(std::chrono::duration<double>(o.idle_s));  // a long macro solve
  farm.stop();
  return o.idle_s > 0.0 ? check_idle_cost(o, 0.0) : 0;
}

}  // namespace

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  CLI::App app("farm driver for the comm MPI tests");
  DriverOptions o;
  app.add_option("--out", o.out, "results file (rank 0)")->required();
  app.add_option("--gps", o.gps, "number of gps");
  app.add_option("--steps", o.steps, "load steps");
  app.add_option("--checkpoint", o.checkpoint, "checkpoint file");
  app.add_option("--checkpoint-at", o.checkpoint_at, "write the checkpoint after this step");
  app.add_option("--restart", o.restart, "continue from this checkpoint");
  app.add_flag("--rotate", o.rotate, "move every gp to the next rank after each step");
  app.add_option("--threshold", o.threshold, "rebalance threshold (max/mean load)");
  app.add_option("--watchdog", o.watchdog_s, "watchdog deadline (s)");
  app.add_option("--cost", o.cost_s, "busy time per evaluation (s)");
  app.add_option("--failure", o.failure, "none, raise, not-converged or hang")
      ->check(CLI::IsMember({"none", "raise", "not-converged", "hang"}));
  app.add_option("--failure-gp", o.failure_gp, "gp that fails");
  app.add_option("--failure-level", o.failure_level, "kappa (or increment) at which it fails");
  app.add_option("--idle", o.idle_s, "master idle time at the end, with the workers waiting (s)");
  app.add_option("--max-idle-cpu", o.max_idle_cpu, "CPU time a waiting worker may use (s)");
  int status = 0;
  try {
    app.parse(argc, argv);
    status = run(o);
  } catch (const CLI::ParseError& e) {
    status = app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "farm driver: " << e.what() << std::endl;
    status = 1;
  }
  MPI_Finalize();
  return status;
}
