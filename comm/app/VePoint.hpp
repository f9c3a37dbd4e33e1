#pragma once
/// A DEM volume element as a farm point: micro::VolumePoint seen through the macro contract.
///
/// Owns its VolumePoint by value. The only work here is translating micro's VeResponse into
/// macro's PointResponse (a VE that did not reach equilibrium is a failed trial, ok = false,
/// which the macro side answers by cutting the load step).
#include "macro/MaterialPoints.hpp"
#include "micro/VolumePoint.hpp"

namespace csm::app {

/// A DEM volume element as a farm point (comm/FarmPoint.hpp); owns its micro::VolumePoint.
class VePoint {
 public:
  VePoint() = default;
  explicit VePoint(micro::VolumePoint point) : point_(std::move(point)) {}

  macro::PointResponse evaluate(const macro::Tensor2& F, bool want_tangent);
  /// The explicit step: the committed VE advances under L for dt (micro::VolumePoint::advance).
  macro::PointResponse advance(const macro::Tensor2& L, double dt);
  void commit() { point_.commit(); }
  void rollback() { point_.rollback(); }
  std::int64_t break_overloaded_bonds() { return point_.break_overloaded_bonds(); }
  std::int64_t allow_avalanche_starts() { return point_.allow_avalanche_starts(); }

  [[nodiscard]] micro::FlatState flatten() const { return point_.flatten(); }
  static VePoint unflatten(const micro::FlatState& flat) {
    return VePoint(micro::VolumePoint::unflatten(flat));
  }
  [[nodiscard]] const micro::VolumePoint& volume_point() const { return point_; }

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& point_;
  }

 private:
  micro::VolumePoint point_;
};

/// micro's answer in macro's words.
macro::PointResponse to_point_response(const micro::VeResponse& r);

}  // namespace csm::app
