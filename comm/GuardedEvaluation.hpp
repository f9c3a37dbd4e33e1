#pragma once
/// One answer of a farm point (a trial evaluation or an explicit advance), with exceptions and
/// non-finite results caught.
#include "comm/FarmPoint.hpp"
#include "comm/ResponseRecord.hpp"

#include <chrono>
#include <exception>
#include <stdexcept>

namespace csm::comm {

/// True when σ, P and (if present) A are all finite.
inline bool is_finite(const macro::PointResponse& r) {
  return r.cauchy.allFinite() && r.piola.allFinite() && (!r.has_tangent || r.tangent.allFinite());
}

/// Runs `call` (one answer of a point) into `out`: an exception becomes PointStatus::raised with
/// its message in out.failure, a NaN or infinity a physical failure (NaN never leaves a point),
/// and a point that does not time itself gets the measured wall time (the farm's cost).
template <class Call>
PointStatus answer_guarded(Call&& call, macro::PointResponse& out) {
  const auto start = std::chrono::steady_clock::now();
  PointStatus status = PointStatus::ok;
  try {
    out = call();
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

/// Evaluates `point` at F into `out`, guarded as answer_guarded.
template <FarmPoint P>
PointStatus evaluate_guarded(P& point, const macro::Tensor2& F, bool want_tangent,
                             macro::PointResponse& out) {
  return answer_guarded([&] { return point.evaluate(F, want_tangent); }, out);
}

/// Advances `point` under L for dt into `out`, guarded as answer_guarded; a point type without
/// dynamics raises.
template <FarmPoint P>
PointStatus advance_guarded(P& point, const macro::Tensor2& L, double dt,
                            macro::PointResponse& out) {
  return answer_guarded(
      [&]() -> macro::PointResponse {
        if constexpr (DynamicFarmPoint<P>)
          return point.advance(L, dt);
        else
          throw std::logic_error("this material point has no explicit dynamics");
      },
      out);
}

}  // namespace csm::comm
