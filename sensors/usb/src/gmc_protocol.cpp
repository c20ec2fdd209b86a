#include "sfc/usb/gmc_protocol.hpp"

#include <cctype>

namespace sfc::usb::gmc {

std::optional<VersionReply> parse_version(std::span<const uint8_t> reply, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<VersionReply> {
    if (error) *error = "GMC version reply " + why;
    return std::nullopt;
  };
  if (reply.size() != version_reply_bytes)
    return fail("has " + std::to_string(reply.size()) + " bytes, expected " + std::to_string(version_reply_bytes));
  std::string text(reply.begin(), reply.end());
  for (char c : text)
    if (!std::isprint(static_cast<unsigned char>(c)))
      return fail("holds non-printable bytes; expected ASCII such as 'GMC-320Re 4.20'");
  if (text.rfind("GMC-", 0) != 0) return fail("'" + text + "' does not start with 'GMC-'; is this a GQ GMC counter?");
  size_t model_end = 4;
  while (model_end < text.size() && std::isdigit(static_cast<unsigned char>(text[model_end]))) ++model_end;
  if (model_end == 4) return fail("'" + text + "' has no model number after 'GMC-'");
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return VersionReply{text.substr(0, model_end), text.substr(model_end), text};
}

std::optional<uint16_t> parse_cpm(std::span<const uint8_t> reply, std::string* error) {
  if (reply.size() != cpm_reply_bytes) {
    if (error)
      *error = "GMC CPM reply has " + std::to_string(reply.size()) + " bytes, expected " + std::to_string(cpm_reply_bytes);
    return std::nullopt;
  }
  return static_cast<uint16_t>(reply[0] << 8 | reply[1]);
}

}  // namespace sfc::usb::gmc
