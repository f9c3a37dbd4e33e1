#pragma once
/// Writes curve.csv, a row per converged load step, as an observer of the biaxial test.
///
/// Owns the open file. It refuses to overwrite an existing file; on a restart the rows of the
/// start state are written first, so the new file holds the whole curve. Full precision (%.17g)
/// and a flush after every row, so a crash loses nothing already converged.
#include "macro/BiaxialObserver.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace csm::macro {

class CurveCsvWriter : public BiaxialObserver {
 public:
  static constexpr const char* header =
      "step,axial_strain,q,p,sigma1,sigma3,volumetric_strain,newton_iterations,wall_s,dem_steps,"
      "dem_evaluations,residual_ratio,equilibrium,rupture_passes,negative_pivots,"
      "implicit_evaluations,implicit_iterations,fallbacks,avalanches";
  /// The explicit scheme's further columns (CurveRow's energies; newton_iterations is then
  /// the row's macro steps).
  static constexpr const char* kDynamicsHeader =
      ",time,kinetic_energy,ve_kinetic_energy,external_work,internal_work,damping_work,"
      "settle_steps";

  /// Throws std::runtime_error naming the path if it exists or cannot be created. With
  /// `dynamics`, the rows carry the explicit scheme's columns as well.
  explicit CurveCsvWriter(const std::string& path, const std::vector<CurveRow>& previous = {},
                          bool dynamics = false);
  ~CurveCsvWriter() override;
  CurveCsvWriter(const CurveCsvWriter&) = delete;
  CurveCsvWriter& operator=(const CurveCsvWriter&) = delete;

  void on_step(const StepSnapshot& snapshot) override { write(snapshot.row); }

  /// One CSV line (no newline) for a row, with the dynamics columns if asked.
  static std::string format(const CurveRow& row, bool dynamics = false);

 private:
  void write(const CurveRow& row);

  std::string path_;
  bool dynamics_ = false;
  std::FILE* file_ = nullptr;
};

}  // namespace csm::macro
