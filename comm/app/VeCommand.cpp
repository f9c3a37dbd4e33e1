// csm ve: drive one volume element along a mixed-control path (PATH.csv) and write ve.csv, the
// material-point test researchers calibrate with. Just over 250 lines: the three sources of the
// VE and the path's driving loop share the command's options, and read best in one place.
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
#include "micro/MixedControl.hpp"
#include "micro/PathFiles.hpp"
#include "micro/Preparation.hpp"
#include "micro/VolumePoint.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

namespace csm::app {
namespace {

namespace fs = std::filesystem;

/// An input file of csm ve that cannot be used (exit 2); the message names the file.
class VeInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The VE to drive and the contact law it is driven with.
struct DrivenVolume {
  micro::VolumeElement ve;
  micro::ContactParameters contact;
};

std::ifstream open_input(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw VeInputError("cannot read '" + path + "'");
  return in;
}

/// The scene's packing 0 at σ3, the state csm run starts a Gauss point from, with the scene's
/// contact law.
DrivenVolume from_scene(const config::Scene& scene) {
  SceneVolumes volumes(scene);
  return {volumes.confined(0), contact_parameters(scene)};
}

/// State 0 of a `csm prepare` file, with the contact law stored beside it.
DrivenVolume from_prepared(const std::string& path) {
  try {
    const comm::CheckpointReader reader(MPI_COMM_SELF, path, std::nullopt);
    if (reader.gp_count() == 0) throw VeInputError("it holds no VE state");
    const micro::VolumePoint point = micro::VolumePoint::unflatten(reader.state(0));
    return {point.committed(), point.contact()};
  } catch (const std::exception& e) {  // unreadable, damaged, or not VE states
    throw VeInputError("--ve '" + path + "': " + e.what());
  }
}

/// A packing file used as given: the scene's dimensionless contact law made dimensional with
/// σ0 = preparation.pressure and ⟨a⟩ = the packing's own mean radius (DESIGN.md).
DrivenVolume from_packing(const std::string& path, bool bond_touching, const config::Scene& scene) {
  std::ifstream in = open_input(path);
  const micro::Packing packing = micro::read_packing(in, path);
  double radius_sum = 0.0;
  for (const Eigen::Vector3d& disk : packing.disks) radius_sum += disk.z();
  config::Scene own_radius = scene;
  own_radius.grains.mean_radius = radius_sum / static_cast<double>(packing.disks.size());
  const micro::ContactParameters contact = contact_parameters(own_radius);
  return {micro::volume_element_from_packing(packing.cell, packing.disks, contact,
                                             scene.grains.density, bond_touching),
          contact};
}

/// The VE the options name; a malformed packing or cache is a VeInputError.
DrivenVolume volume_to_drive(const VeOptions& options, const config::Scene& scene) {
  try {
    if (!options.ve_file.empty()) return from_prepared(options.ve_file);
    if (!options.packing_csv.empty())
      return from_packing(options.packing_csv, options.bond_touching, scene);
    return from_scene(scene);
  } catch (const std::invalid_argument& e) {
    throw VeInputError(e.what());
  } catch (const comm::CheckpointError& e) {
    throw VeInputError("preparation.cache: " + std::string(e.what()));
  } catch (const CacheMismatch& e) {
    throw VeInputError(e.what());
  }
}

std::vector<micro::PathRow> read_path_file(const std::string& path) {
  std::ifstream in = open_input(path);
  try {
    return micro::read_path(in, path);
  } catch (const std::invalid_argument& e) {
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

/// A = ∂P/∂F of `ve` at the F it stands at, by the scene's tangent settings (a numerical tangent
/// drives copies of it); the tangent's own failure is the row's failure.
micro::VeResponse tangent_at(const micro::VolumeElement& ve,
                             const micro::ContactParameters& contact, const config::Scene& scene) {
  micro::VolumePoint point(ve, contact, dynamics_settings(scene), tangent_settings(scene));
  return point.evaluate(ve.deformation_gradient(), true);
}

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
  const micro::DynamicsSettings dynamics = dynamics_settings(scene);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    micro::VeResponse r = micro::drive_path(driven.ve, {rows[k]}, driven.contact, dynamics).front();
    csv.write(k + 1, r);
    print_root(progress_line(k + 1, r));
    if (r.converged && tangents) {
      const micro::VeResponse t = tangent_at(driven.ve, driven.contact, scene);
      if (t.has_tangent)
        tangents->write(k + 1, t.tangent);
      else
        r = t;
    }
    if (!r.converged) {
      report_error("ve", "row " + std::to_string(k + 1) + " of " + options.path_csv +
                             " did not converge: " + r.failure + " (ve.csv holds rows 1.." +
                             std::to_string(k + 1) + ")");
      return kRunFailed;
    }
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
