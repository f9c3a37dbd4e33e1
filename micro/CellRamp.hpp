#pragma once
/// The path of the cell from one matrix to another, rigid rotation kept rigid (value type).
///
/// H(τ) = R(τφ)·(I + τ(U − I))·H_c for τ ∈ [0, 1], with ΔF = H_end·H_c⁻¹ = R(φ)U its polar
/// decomposition. The stretch factor I + τ(U − I) is symmetric and commutes with its rate, so the
/// affine spin ½(L₂₁ − L₁₂) of the path, L = Ḣ·H⁻¹, integrates to exactly τφ: what the DEM's
/// springs turn with (ContactForces) over a dynamic ramp, and what the implicit increment's
/// sub-increments load them with.
#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>

namespace csm::micro {

class CellRamp {
 public:
  CellRamp(const Eigen::Matrix2d& H_start, const Eigen::Matrix2d& H_end) : H_start_(H_start) {
    const Eigen::Matrix2d dF = H_end * H_start.inverse();
    phi_ = std::atan2(dF(1, 0) - dF(0, 1), dF(0, 0) + dF(1, 1));
    stretch_ = rotation(-phi_) * dF;
    size_ = (dF - Eigen::Matrix2d::Identity()).norm();
  }
  [[nodiscard]] Eigen::Matrix2d at(double tau) const {
    const Eigen::Matrix2d U =
        Eigen::Matrix2d::Identity() + tau * (stretch_ - Eigen::Matrix2d::Identity());
    return rotation(tau * phi_) * U * H_start_;
  }
  /// |ΔF − I|_F of the whole path.
  [[nodiscard]] double size() const { return size_; }
  /// φ, the rigid rotation of the whole path.
  [[nodiscard]] double spin() const { return phi_; }

 private:
  static Eigen::Matrix2d rotation(double phi) {
    Eigen::Matrix2d R;
    R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
    return R;
  }

  Eigen::Matrix2d H_start_, stretch_;
  double phi_ = 0.0, size_ = 0.0;
};

}  // namespace csm::micro
