#pragma once
/// A VE failure injected on purpose, for the fault tests: environment variable
/// CSM_INJECT_VE_FAILURE=KIND:STRAIN, KIND `throw` or `nan`. Unset (the default), nothing happens.
///
/// Every VE whose committed state has |F22 - 1| > STRAIN throws on its evaluations (`throw`: the
/// farm's FarmError path) or answers a NaN stress (`nan`: a failed trial, cut back like a VE out
/// of budget). So the run fails in the load step after the first one that commits beyond
/// STRAIN, whatever the Newton iterates do, and at the same step on any rank count.
#include "macro/MaterialPoints.hpp"

#include <optional>

namespace csm::app {

/// The parsed CSM_INJECT_VE_FAILURE.
struct VeFault {
  bool raise = true;    ///< throw (true) or answer NaN (false)
  double strain = 0.0;  ///< committed |F22 - 1| above which it fires

  [[nodiscard]] bool fires(const macro::Tensor2& committed_F) const;
  /// Throws (raise) or makes `response` non-finite.
  void apply(macro::PointResponse& response) const;
};

/// The injected fault of this process, parsed once; throws std::invalid_argument naming the
/// variable on a malformed value.
const std::optional<VeFault>& injected_ve_fault();

}  // namespace csm::app
