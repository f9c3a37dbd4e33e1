// Timed program for the MPI farm (run under mpirun): material-point throughput at a fixed cost
// per evaluation, message bytes per gp and iteration, and checkpoint write/read time per state.
// Google Benchmark does not fit a master-worker program, so this times whole phases on rank 0.
#include "comm/MpiFarm.hpp"
#include "tests/comm/DamagePoint.hpp"

#include <CLI/CLI.hpp>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

namespace {

using csm::comm::testing::DamagePoint;
using csm::comm::testing::DamageSettings;
using Farm = csm::comm::MpiFarm<DamagePoint>;

/// Settings of one benchmark run.
struct BenchOptions {
  std::size_t gps = 64;
  double cost_s = 2e-3;
  int iterations = 10;
  std::size_t grains = 3750;  ///< 2 columns of 3750 doubles: a 60 kB state
  std::string checkpoint = "farm_bench.h5";
  double idle_s = 2.0;  ///< the master sleeps this long (a stand-in for the macro solve)
};

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// Newton-like iterations: a tangent on every other one, a commit at the end.
void throughput(const BenchOptions& o, Farm& farm, int ranks) {
  std::vector<csm::macro::Tensor2> F(o.gps, csm::macro::Tensor2::Identity());
  for (std::size_t gp = 0; gp < o.gps; ++gp) F[gp](0, 0) -= 1e-4 * double(gp % 7);
  std::vector<csm::macro::PointResponse> out;
  farm.evaluate(F, true, out);  // warm-up
  farm.rollback();
  const auto start = std::chrono::steady_clock::now();
  for (int it = 0; it < o.iterations; ++it) farm.evaluate(F, it % 2 == 0, out);
  farm.commit();
  const double wall = seconds(start);
  const double rate = double(o.gps) * o.iterations / wall;
  std::printf(
      "ranks %d: %zu gps x %d iterations at %.3g s per evaluation: %.3f s, %.1f gp/s "
      "(ideal %.1f gp/s, efficiency %.3f)\n",
      ranks, o.gps, o.iterations, o.cost_s, wall, rate, ranks / o.cost_s, rate * o.cost_s / ranks);
  std::printf("message bytes per remote gp evaluation: %.1f (tangent every other iteration)\n",
              farm.traffic().bytes_per_gp());
}

/// CPU time (user + system) of this process so far.
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void checkpoint(const BenchOptions& o, Farm& farm) {
  std::filesystem::remove(o.checkpoint);
  csm::comm::MacroSection macro;
  macro.reals["u"] = std::vector<double>(2 * 341, 0.25);  // a 5x10 Q8 mesh's displacements
  const auto start = std::chrono::steady_clock::now();
  farm.write_checkpoint(o.checkpoint, {"bench scene", "bench"}, macro);
  const double wall = seconds(start);
  const double bytes = double(std::filesystem::file_size(o.checkpoint));
  std::printf("checkpoint write: %zu states, %.2f MB, %.3f s, %.3f ms per state (%.1f kB each)\n",
              o.gps, bytes / 1e6, wall, 1e3 * wall / double(o.gps), bytes / double(o.gps) / 1e3);
}

/// Each rank's CPU time over the farm phase, against its share of the evaluations: a waiting
/// rank that spun would add the master's idle time to its own.
void report_cpu(double cpu, const BenchOptions& o, int rank, int ranks) {
  std::vector<double> all(std::size_t(ranks), 0.0);
  csm::comm::check_mpi(
      MPI_Gather(&cpu, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, 0, MPI_COMM_WORLD), "MPI_Gather");
  if (rank != 0) return;
  const double share = double(o.gps) * (o.iterations + 1) * o.cost_s / ranks;
  for (int r = 0; r < ranks; ++r)
    std::printf("rank %d: %.3f s CPU for about %.3f s of evaluations and %.1f s of master idling\n",
                r, all[std::size_t(r)], share, o.idle_s);
}

int run(const BenchOptions& o) {
  const int rank = csm::comm::rank_of(MPI_COMM_WORLD), ranks = csm::comm::size_of(MPI_COMM_WORLD);
  DamageSettings s;
  s.cost_s = o.cost_s;
  s.grains = o.grains;
  const double cpu_start = cpu_seconds();
  {
    Farm farm(MPI_COMM_WORLD, o.gps, [&](std::size_t gp) { return DamagePoint(gp, s); });
    if (!farm.is_master()) {
      farm.serve();
    } else {
      throughput(o, farm, ranks);
      // The workers wait for a command while the master is busy elsewhere (a macro solve).
      std::this_thread::sleep_for(std::chrono::duration<double>(o.idle_s));
      checkpoint(o, farm);
      farm.stop();
    }
  }
  report_cpu(cpu_seconds() - cpu_start, o, rank, ranks);
  // Restart read: every rank opens the file and reads the states of a block of gps.
  csm::comm::check_mpi(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
  const auto start = std::chrono::steady_clock::now();
  std::size_t read = 0;
  {
    csm::comm::CheckpointReader reader(MPI_COMM_WORLD, o.checkpoint, o.gps);
    for (std::size_t gp = std::size_t(rank); gp < o.gps; gp += std::size_t(ranks), ++read)
      (void)DamagePoint::unflatten(reader.state(gp));
  }
  csm::comm::check_mpi(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
  const double wall = seconds(start);
  if (rank == 0)
    std::printf("checkpoint read on %d ranks: %.3f s, %.3f ms per state (rank 0 read %zu)\n", ranks,
                wall, 1e3 * wall * ranks / double(o.gps), read);
  if (rank == 0) std::filesystem::remove(o.checkpoint);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  CLI::App app("MPI farm benchmark: throughput, message size, checkpoint time");
  BenchOptions o;
  app.add_option("--gps", o.gps, "number of gps");
  app.add_option("--cost", o.cost_s, "busy time per evaluation (s)");
  app.add_option("--iterations", o.iterations, "timed evaluations of all gps");
  app.add_option("--grains", o.grains, "rows of the grain table (2 doubles each)");
  app.add_option("--checkpoint", o.checkpoint, "checkpoint file written and read");
  app.add_option("--idle", o.idle_s, "master sleep while the workers wait (s)");
  int status = 0;
  try {
    app.parse(argc, argv);
    status = run(o);
  } catch (const CLI::ParseError& e) {
    status = app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "farm benchmark: %s\n", e.what());
    status = 1;
  }
  MPI_Finalize();
  return status;
}
