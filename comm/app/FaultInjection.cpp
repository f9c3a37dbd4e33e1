#include "comm/app/FaultInjection.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace csm::app {
namespace {

std::optional<VeFault> parse_ve_fault(const char* text) {
  if (!text || !*text) return std::nullopt;
  const std::string value = text;
  const std::size_t colon = value.find(':');
  const std::string kind = value.substr(0, colon);
  VeFault fault;
  fault.raise = kind == "throw";
  char* end = nullptr;
  const char* number = colon == std::string::npos ? "" : text + colon + 1;
  fault.strain = std::strtod(number, &end);
  if ((kind != "throw" && kind != "nan") || end == number || *end != '\0' || !(fault.strain >= 0.0))
    throw std::invalid_argument("CSM_INJECT_VE_FAILURE='" + value +
                                "' is not KIND:STRAIN with KIND throw or nan and STRAIN >= 0");
  return fault;
}

}  // namespace

bool VeFault::fires(const macro::Tensor2& committed_F) const {
  return std::abs(committed_F(1, 1) - 1.0) > strain;
}

void VeFault::apply(macro::PointResponse& response) const {
  if (raise)
    throw std::runtime_error(
        "injected VE failure (CSM_INJECT_VE_FAILURE): committed |F22 - 1| above " +
        std::to_string(strain));
  response.cauchy(0, 0) = std::numeric_limits<double>::quiet_NaN();
  response.piola(0, 0) = std::numeric_limits<double>::quiet_NaN();
}

const std::optional<VeFault>& injected_ve_fault() {
  static const std::optional<VeFault> fault = parse_ve_fault(std::getenv("CSM_INJECT_VE_FAILURE"));
  return fault;
}

}  // namespace csm::app
