#pragma once
/// FieldsWriter: appends one group of per-gp fields per output step to `fields.h5`.
///
/// Layout (format "csm-fields", version 1): root attributes `format`, `version`; `/mesh` with
/// datasets `nodes` (n x 2), `elements` (n_el x 8, int64, 0-based), `gauss_points` (n_gp x 2,
/// reference) and attributes `nx`, `ny`; `/steps/NNNNNN` (6-digit step) with attributes step,
/// axial_strain, q, p and datasets displacement, gp_coordinates, F, green_lagrange (E11, E22,
/// E12), von_mises_strain, cauchy, void_ratio, coordination, cohesive_coordination,
/// broken_bonds (int64), ve_cost; `/loading` (when given) with attributes test, platen,
/// confining_pressure. The writer owns the open file; the caller keeps its data.
/// Serial HDF5 use from rank 0 only: the file is created with the default access list.
#include "comm/output/FieldSnapshot.hpp"
#include "comm/output/Hdf5Io.hpp"

#include <filesystem>
#include <optional>

namespace csm::output {

/// What to do with the fields file at construction.
enum class FieldsFileMode {
  create,  ///< a new run: an existing file is an error (never overwritten)
  append   ///< a restart: open the existing file (same mesh) or create it if absent
};

/// The writer of one run's fields.h5 (see above); owns the open HDF5 file.
class FieldsWriter {
 public:
  inline static const char* const kFormatName = "csm-fields";
  /// Version 2: every dataset carries a Fletcher32 checksum. A version-1 file (none) is still
  /// appended to, with a warning; the steps it gains carry checksums.
  static constexpr std::int64_t kFormatVersion = 2;
  static constexpr std::int64_t kUncheckedFormatVersion = 1;

  /// In append mode, `resume_after` is the step of the checkpoint the run restarts from: the
  /// steps stored after it (written before the interruption, about to be written again) are
  /// moved under `/superseded/after_NNNNNN[_k]/`, kept but out of `/steps`. A negative value
  /// moves nothing, and a repeated step is then refused.
  /// `loading`, if given, is written into a new file (an existing one keeps what it has).
  FieldsWriter(std::filesystem::path path, MeshView mesh, FieldsFileMode mode,
               std::int64_t resume_after = -1, std::optional<LoadingView> loading = {});

  /// Writes `/steps/NNNNNN` and flushes the file, so a crash later keeps this step.
  /// A step already in the file is refused (std::runtime_error), never overwritten.
  void write(const FieldSnapshot& snapshot);

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  void create_file();
  void open_existing();
  void supersede_steps_after(std::int64_t step);

  std::filesystem::path path_;
  MeshView mesh_;
  std::optional<LoadingView> loading_;
  h5::H5Id file_;
};

}  // namespace csm::output
