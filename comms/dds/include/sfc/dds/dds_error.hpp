// Errors from the Cyclone DDS C API, as exceptions that say which call failed, on what, and why.
//
// Every dds_* call in sfc_dds goes through check(), which turns a negative return code into a
// DdsError whose message names the call, its subject and dds_strretcode()'s text:
//   "dds_create_writer(topic 'SfcAlarm', partitions [experts]) failed: Bad Parameter (-3)".
//
//   dds_entity_t w = sfc::dds::check(dds_create_writer(pub, topic, qos, nullptr),
//                                    "dds_create_writer", "topic 'SfcAlarm'");
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include <dds/dds.h>

namespace sfc::dds {

class DdsError : public std::runtime_error {
 public:
  DdsError(dds_return_t code, const std::string& message) : std::runtime_error(message), code_(code) {}
  // The DDS_RETCODE_* value of the failing call (0 for failures detected before any call).
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

// The text of a DDS return code, e.g. "Timeout (-10)".
std::string retcode_text(dds_return_t code);

// Returns `result` when it is not negative, otherwise throws DdsError naming `call` and `subject`.
dds_return_t check(dds_return_t result, std::string_view call, std::string_view subject);

}  // namespace sfc::dds
