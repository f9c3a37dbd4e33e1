// csm ve: drive one volume element along a mixed-control path (PATH.csv) and write ve.csv, the
// material-point test researchers calibrate with. The VE's sources and the driving loop are
// VeDriver.hpp's (the Python module drives with them too); here are the files and the screen.
//
// The VE comes from the scene (its packing 0, prepared or read from preparation.cache, at the
// test's confining pressure as csm run's Gauss points start: consolidated from σ0 to σ3 when
// loading.confining_pressure differs from preparation.pressure), from a
// `csm prepare` file (--ve: its first state, with the contact law it was prepared with), or from
// a packing file used as given (--packing). Rank 0 does all the work; the other ranks return at
// once with success. Bad input (path, packing or VE file) exits 2 before anything is driven.
#include "comm/Checkpoint.hpp"
#include "comm/app/Commands.hpp"
#include "comm/app/Console.hpp"
#include "comm/app/InputChecks.hpp"
#include "comm/app/SceneModels.hpp"
#include "comm/app/SceneVolumes.hpp"
#include "comm/app/VeDriver.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace csm::app {
namespace {

namespace fs = std::filesystem;

/// The VE the options name; a malformed packing or cache is a VeInputError.
DrivenVolume volume_to_drive(const VeOptions& options, const config::Scene& scene) {
  try {
    if (!options.ve_file.empty()) {
      const micro::VolumePoint point = point_from_file(options.ve_file, 0, "--ve");
      return {point.committed(), point.contact()};
    }
    if (!options.packing_csv.empty())
      return volume_from_packing(options.packing_csv, options.bond_touching, scene);
    return volume_from_scene(scene);
  } catch (const std::invalid_argument& e) {
    throw VeInputError(e.what());
  } catch (const comm::CheckpointError& e) {
    throw VeInputError("preparation.cache: " + std::string(e.what()));
  } catch (const CacheMismatch& e) {
    throw VeInputError(e.what());
  }
}

/// A CSV file csm ve writes: created new (never overwriting one), its header first, each line
/// flushed as it is written so a crash loses nothing already driven. Owns the open file.
class CsvFile {
 public:
  CsvFile(const fs::path& path, const std::string& header) : file_(std::fopen(path.c_str(), "wx")) {
    if (!file_)
      throw std::runtime_error("cannot create " + path.string() + ": " + std::strerror(errno));
    line(header);
  }
  ~CsvFile() { std::fclose(file_); }
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;

  void line(const std::string& text) {
    std::fprintf(file_, "%s\n", text.c_str());
    std::fflush(file_);
  }

 private:
  std::FILE* file_;
};

/// ve.csv: a row per path row, full precision.
class VeCsv {
 public:
  explicit VeCsv(const fs::path& path)
      : file_(path,
              "step,F11,F12,F21,F22,s11,s12,s21,s22,void_ratio,coordination,"
              "cohesive_coordination,broken_bonds,dem_steps,converged") {}

  void write(std::size_t step, const micro::VeResponse& r) {
    const Eigen::Matrix2d& F = r.deformation_gradient;
    const Eigen::Matrix2d& s = r.cauchy;
    char row[512];
    std::snprintf(row, sizeof row,
                  "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%lld,"
                  "%lld,%d",
                  step, F(0, 0), F(0, 1), F(1, 0), F(1, 1), s(0, 0), s(0, 1), s(1, 0), s(1, 1),
                  r.void_ratio, r.coordination, r.cohesive_coordination,
                  static_cast<long long>(r.broken_bonds), static_cast<long long>(r.dem_steps),
                  r.converged ? 1 : 0);
    file_.line(row);
  }

 private:
  CsvFile file_;
};

/// tangent.csv: a row per path row, step then A_ijkl = ∂P_ij/∂F_kl (1-based indices, ij-major:
/// A1111, A1112, A1121, A1122, A1211, ..., A2222), full precision.
class TangentCsv {
 public:
  explicit TangentCsv(const fs::path& path) : file_(path, header()) {}

  void write(std::size_t step, const Eigen::Matrix4d& A) {
    std::string row = std::to_string(step);
    char value[32];
    for (int ij = 0; ij < 4; ++ij)
      for (int kl = 0; kl < 4; ++kl) {
        std::snprintf(value, sizeof value, ",%.17g", A(ij, kl));
        row += value;
      }
    file_.line(row);
  }

 private:
  static std::string header() {
    std::string h = "step";
    for (int ij = 0; ij < 4; ++ij)
      for (int kl = 0; kl < 4; ++kl)
        h += ",A" + std::to_string(ij / 2 + 1) + std::to_string(ij % 2 + 1) +
             std::to_string(kl / 2 + 1) + std::to_string(kl % 2 + 1);
    return h;
  }
  CsvFile file_;
};

/// The screen line of one row; q = s11 − s22 is the deviator of axial compression along 2.
std::string progress_line(std::size_t step, const micro::VeResponse& r) {
  const Eigen::Matrix2d& s = r.cauchy;
  char line[192];
  std::snprintf(line, sizeof line,
                "step %zu: F22 = %.6f, s11 = %.6g Pa, s22 = %.6g Pa, q = %.6g Pa, broken bonds "
                "%lld, %lld DEM steps%s\n",
                step, r.deformation_gradient(1, 1), s(0, 0), s(1, 1), s(0, 0) - s(1, 1),
                static_cast<long long>(r.broken_bonds), static_cast<long long>(r.dem_steps),
                r.converged ? "" : " (not converged)");
  return line;
}

/// Rank 0: drives the rows one by one (so each is written as soon as it is done) and stops at
/// the first row that did not reach equilibrium.
int drive_and_write(const VeOptions& options, const config::Scene& scene) {
  const std::vector<micro::PathRow> rows = read_path_file(options.path_csv);
  DrivenVolume driven = volume_to_drive(options, scene);
  print_root("VE: " + std::to_string(driven.ve.grain_count()) + " grains, " +
             std::to_string(driven.ve.bonded_count()) + " bonds; " + std::to_string(rows.size()) +
             " path rows\n");
  fs::create_directories(options.out_dir);
  VeCsv csv(fs::path(options.out_dir) / "ve.csv");
  std::optional<TangentCsv> tangents;
  if (options.tangent) tangents.emplace(fs::path(options.out_dir) / "tangent.csv");
  const DriveOutcome outcome = drive_rows(
      driven, rows, dynamics_settings(scene), scene.solver.max_rupture_passes,
      tangent_settings(scene), options.tangent, [&](std::size_t step, const DrivenRow& row) {
        csv.write(step, row.response);
        print_root(progress_line(step, row.response));
        if (row.has_tangent) tangents->write(step, row.tangent);
      });
  if (outcome.failed) {
    report_error("ve", "row " + std::to_string(outcome.rows) + " of " + options.path_csv +
                           " did not converge: " + outcome.failure + " (ve.csv holds rows 1.." +
                           std::to_string(outcome.rows) + ")");
    return kRunFailed;
  }
  return kSuccess;
}

}  // namespace

int ve_command(const VeOptions& options) {
  const auto scene = load_scene(options.scene, "ve");
  if (!scene || !check_ve_inputs(options, *scene)) return kBadInput;
  if (!is_root()) return kSuccess;
  try {
    return drive_and_write(options, *scene);
  } catch (const VeInputError& e) {
    report_error("ve", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    report_error("ve", e.what());
    return kRunFailed;
  }
}

}  // namespace csm::app
