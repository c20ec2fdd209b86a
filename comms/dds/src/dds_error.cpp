#include "sfc/dds/dds_error.hpp"

namespace sfc::dds {

std::string retcode_text(dds_return_t code) {
  return std::string(dds_strretcode(code)) + " (" + std::to_string(code) + ")";
}

dds_return_t check(dds_return_t result, std::string_view call, std::string_view subject) {
  if (result >= 0) return result;
  std::string message(call);
  message += "(";
  message += subject;
  message += ") failed: ";
  message += retcode_text(result);
  throw DdsError(result, message);
}

}  // namespace sfc::dds
