#pragma once
/// One trial evaluation of a farm point, with exceptions and non-finite results caught.
#include "comm/FarmPoint.hpp"
#include "comm/ResponseRecord.hpp"

#include <chrono>
#include <exception>

namespace csm::comm {

/// True when σ, P and (if present) A are all finite.
inline bool is_finite(const macro::PointResponse& r) {
  return r.cauchy.allFinite() && r.piola.allFinite() && (!r.has_tangent || r.tangent.allFinite());
}

/// Evaluates `point` at F into `out`: an exception becomes PointStatus::raised with its
/// message in out.failure, a NaN or infinity a physical failure (NaN never leaves a point),
/// and a point that does not time itself gets the measured wall time (the farm's cost).
template <FarmPoint P>
PointStatus evaluate_guarded(P& point, const macro::Tensor2& F, bool want_tangent,
                             macro::PointResponse& out) {
  const auto start = std::chrono::steady_clock::now();
  PointStatus status = PointStatus::ok;
  try {
    out = point.evaluate(F, want_tangent);
    if (out.ok && !is_finite(out)) {
      out.ok = false;
      out.failure = "non-finite stress or tangent";
    }
    if (!out.ok) status = PointStatus::not_converged;
  } catch (const std::exception& e) {
    out = macro::PointResponse{};
    out.ok = false;
    out.failure = e.what();
    status = PointStatus::raised;
  } catch (...) {
    out = macro::PointResponse{};
    out.ok = false;
    out.failure = "unknown exception";
    status = PointStatus::raised;
  }
  if (out.stats.wall_s <= 0.0)
    out.stats.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return status;
}

}  // namespace csm::comm
