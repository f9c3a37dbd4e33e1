#include "macro/CurveCsvWriter.hpp"

#include <filesystem>
#include <stdexcept>

namespace csm::macro {

CurveCsvWriter::CurveCsvWriter(const std::string& path, const std::vector<CurveRow>& previous,
                               bool dynamics)
    : path_(path), dynamics_(dynamics) {
  if (std::filesystem::exists(path)) {
    throw std::runtime_error("curve file " + path + " exists already: refusing to overwrite it");
  }
  file_ = std::fopen(path.c_str(), "wx");
  if (file_ == nullptr) throw std::runtime_error("cannot create the curve file " + path);
  std::fprintf(file_, "%s%s\n", header, dynamics ? kDynamicsHeader : "");
  for (const CurveRow& row : previous) write(row);
  std::fflush(file_);
}

CurveCsvWriter::~CurveCsvWriter() { std::fclose(file_); }

std::string CurveCsvWriter::format(const CurveRow& r, bool dynamics) {
  char line[640];
  std::snprintf(
      line, sizeof line,
      "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%lld,%lld,%.17g,%d,%d,%d,%lld,%lld,"
      "%lld,%lld",
      r.step, r.axial_strain, r.q, r.p, r.sigma1, r.sigma3, r.volumetric_strain,
      r.newton_iterations, r.wall_s, static_cast<long long>(r.dem_steps),
      static_cast<long long>(r.dem_evaluations), r.residual_ratio, r.equilibrium, r.rupture_passes,
      r.negative_pivots, static_cast<long long>(r.implicit_evaluations),
      static_cast<long long>(r.implicit_iterations), static_cast<long long>(r.fallbacks),
      static_cast<long long>(r.avalanches));
  if (!dynamics) return line;
  char energies[224];
  std::snprintf(energies, sizeof energies, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%lld", r.time,
                r.kinetic_energy, r.ve_kinetic_energy, r.external_work, r.internal_work,
                r.damping_work, static_cast<long long>(r.settle_steps));
  return std::string(line) + energies;
}

void CurveCsvWriter::write(const CurveRow& row) {
  if (std::fprintf(file_, "%s\n", format(row, dynamics_).c_str()) < 0 || std::fflush(file_) != 0) {
    throw std::runtime_error("cannot write to the curve file " + path_);
  }
}

}  // namespace csm::macro
