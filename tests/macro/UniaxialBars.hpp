#pragma once
/// Test materials whose axial response is a 1D law of each gp: zero Poisson, the other
/// components linear elastic, so that a strip of Q8 elements one element wide is a chain of
/// bars in series whose equilibrium path is known in closed form.
///
/// e = 1 − F_yy is the shortening (compression positive) and P_yy = −σ(e) the first Piola
/// stress; P_xx = E_lateral (F_xx − 1), P_xy = G F_xy, P_yx = G F_yx. The gps of one element
/// row (`special_row`, 4 gps per element, element e = iy·nx + ix) follow the special law; the
/// others are linear elastic bars of modulus `bulk_modulus`.
#include "macro/MaterialPoints.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <utility>
#include <vector>

namespace csm::macro::testing {

class UniaxialBarPoints : public MaterialPoints {
 public:
  UniaxialBarPoints(std::size_t count, int nx, int special_row, double bulk_modulus)
      : count_(count), nx_(nx), special_row_(special_row), bulk_modulus_(bulk_modulus) {}

  [[nodiscard]] std::size_t size() const override { return count_; }
  void evaluate(const std::vector<Tensor2>& F, bool want_tangent,
                std::vector<PointResponse>& out) override {
    out.assign(F.size(), PointResponse{});
    for (std::size_t gp = 0; gp < F.size(); ++gp) {
      const double e = 1.0 - F[gp](1, 1);
      const auto [sigma, modulus] =
          special(gp) ? axial(gp, e) : std::pair{bulk_modulus_ * e, bulk_modulus_};
      PointResponse& r = out[gp];
      r.piola << kLateral * (F[gp](0, 0) - 1.0), kShear * F[gp](0, 1), kShear * F[gp](1, 0), -sigma;
      r.cauchy = r.piola * F[gp].transpose() / F[gp].determinant();
      r.has_tangent = want_tangent;
      r.tangent = Tangent4::Zero();
      r.tangent(0, 0) = kLateral;
      r.tangent(1, 1) = kShear;
      r.tangent(2, 2) = kShear;
      r.tangent(3, 3) = modulus;  // ∂P_yy/∂F_yy = dσ/de
    }
  }

 protected:
  /// σ(e) and dσ/de of the special law at gp for the trial shortening e (a trial: the
  /// committed state stays until commit()).
  virtual std::pair<double, double> axial(std::size_t gp, double e) = 0;
  [[nodiscard]] bool special(std::size_t gp) const {
    return static_cast<int>(gp / 4) / nx_ == special_row_;
  }

 private:
  static constexpr double kLateral = 1e9, kShear = 4e8;
  std::size_t count_;
  int nx_, special_row_;
  double bulk_modulus_;
};

/// Linear softening with secant (damage) unloading: elastic to the peak stress `strength` at
/// e0 = strength/E, then σ falls linearly to zero at `ultimate`; a gp unloads and reloads on
/// the secant to the origin of its largest shortening κ.
class SofteningBarPoints : public UniaxialBarPoints {
 public:
  SofteningBarPoints(std::size_t count, int nx, int special_row, double young, double strength,
                     double ultimate)
      : UniaxialBarPoints(count, nx, special_row, young),
        young_(young),
        strength_(strength),
        ultimate_(ultimate),
        committed_(count, 0.0),
        trial_(count, 0.0) {}

  /// The envelope σ(κ) of monotonic loading.
  [[nodiscard]] double envelope(double kappa) const {
    const double e0 = strength_ / young_;
    if (kappa <= e0) return young_ * kappa;
    return strength_ * std::max(0.0, (ultimate_ - kappa) / (ultimate_ - e0));
  }
  void commit() override { committed_ = trial_; }
  void rollback() override { trial_ = committed_; }

 protected:
  std::pair<double, double> axial(std::size_t gp, double e) override {
    const double e0 = strength_ / young_;
    const double kappa = std::max(committed_[gp], e0);
    trial_[gp] = std::max(committed_[gp], e);
    if (e <= kappa) return {envelope(kappa) / kappa * e, envelope(kappa) / kappa};
    const double slope = e < ultimate_ ? -strength_ / (ultimate_ - e0) : 0.0;
    return {envelope(e), slope};
  }

 private:
  double young_, strength_, ultimate_;
  std::vector<double> committed_, trial_;
};

/// A bundle of `strengths.size()` brittle fibres in parallel, each of modulus E/n, fibre k
/// breaking when the shortening exceeds strengths[k]. Trials hold every fibre; the rupture
/// pass breaks, in all gps at once, the fibres overloaded at the last trial.
class FibreBundlePoints : public UniaxialBarPoints {
 public:
  FibreBundlePoints(std::size_t count, int nx, int special_row, double young,
                    std::vector<double> strengths)
      : UniaxialBarPoints(count, nx, special_row, young),
        fibre_modulus_(young / static_cast<double>(strengths.size())),
        strengths_(std::move(strengths)),
        committed_(count, std::vector<char>(strengths_.size(), 1)),
        trial_(committed_),
        last_e_(count, 0.0) {}

  void commit() override { committed_ = trial_; }
  void rollback() override { trial_ = committed_; }
  std::int64_t break_overloaded_bonds() override {
    std::int64_t broken = 0;
    for (std::size_t gp = 0; gp < size(); ++gp) {
      if (!special(gp)) continue;
      for (std::size_t k = 0; k < strengths_.size(); ++k) {
        if (trial_[gp][k] && last_e_[gp] > strengths_[k]) {
          trial_[gp][k] = 0;
          ++broken;
        }
      }
    }
    return broken;
  }
  /// The fibres left intact at a shortening e after every overloaded one broke.
  [[nodiscard]] int intact_at(double e) const {
    return static_cast<int>(
        std::count_if(strengths_.begin(), strengths_.end(), [e](double s) { return s >= e; }));
  }
  [[nodiscard]] double fibre_modulus() const { return fibre_modulus_; }

 protected:
  std::pair<double, double> axial(std::size_t gp, double e) override {
    last_e_[gp] = e;
    const auto intact = static_cast<double>(std::count(trial_[gp].begin(), trial_[gp].end(), 1));
    return {intact * fibre_modulus_ * e, intact * fibre_modulus_};
  }

 private:
  double fibre_modulus_;
  std::vector<double> strengths_;
  std::vector<std::vector<char>> committed_, trial_;
  std::vector<double> last_e_;
};

}  // namespace csm::macro::testing
