#pragma once
/// The fixed-length array of doubles that carries one gp's response between ranks.
///
/// Per gp and Newton iteration (or explicit step) a worker returns σ (4), P (4), the statistics
/// (14), a status and a tangent flag, plus A (16) when the tangent was asked: 24 or 40 doubles,
/// 192 or 320 bytes.
/// Failure texts are rare and travel in a separate message (see ReasonList).
#include "macro/MaterialPoints.hpp"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace csm::comm {

/// How a gp's trial ended.
enum class PointStatus : int {
  ok = 0,             ///< a physical answer
  not_converged = 1,  ///< ok == false: the macro side cuts the step
  raised = 2          ///< the point threw: the farm stops with a FarmError
};

/// Number of doubles of one record.
[[nodiscard]] std::size_t record_length(bool want_tangent);

/// Writes `response` with `status` into `record` (record_length(want_tangent) doubles).
void pack_response(const macro::PointResponse& response, PointStatus status, bool want_tangent,
                   double* record);

/// Reads a record back into `response` (failure text excluded) and returns its status.
PointStatus unpack_response(const double* record, bool want_tangent,
                            macro::PointResponse& response);

/// (gp, reason) pairs of the gps whose trial did not end ok.
using ReasonList = std::vector<std::pair<std::size_t, std::string>>;

/// Encodes reasons as one byte string for a single message.
[[nodiscard]] std::string pack_reasons(const ReasonList& reasons);

/// Decodes pack_reasons' output.
[[nodiscard]] ReasonList unpack_reasons(const std::string& bytes);

}  // namespace csm::comm
