#include "sfc/dds/waitset.hpp"

#include <algorithm>

namespace sfc::dds {

WaitSet::WaitSet(const Participant& participant)
    : waitset_(check(dds_create_waitset(participant.handle()), "dds_create_waitset", "waitset")) {}

WaitSet::~WaitSet() {
  dds_delete(waitset_);
  for (const dds_entity_t c : conditions_) dds_delete(c);   // the readers stay
}

void WaitSet::attach(dds_entity_t reader, const std::string& subject) {
  // A read condition on any sample state: true while the reader holds samples, whether or not
  // they were read, so nothing left behind by a bounded take() is forgotten.
  const dds_entity_t condition = check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition",
                                       subject);
  const dds_return_t rc = dds_waitset_attach(waitset_, condition, reader);
  if (rc < 0) dds_delete(condition);
  check(rc, "dds_waitset_attach", subject);
  conditions_.push_back(condition);
  ready_.resize(conditions_.size());   // room for every attached reader in wait()'s answer
}

bool WaitSet::wait(std::chrono::milliseconds timeout) {
  ready_count_ = 0;
  const dds_return_t n = dds_waitset_wait(waitset_, ready_.empty() ? nullptr : ready_.data(), ready_.size(),
                                          DDS_MSECS(timeout.count()));
  check(n, "dds_waitset_wait", "waitset");
  ready_count_ = std::min(static_cast<std::size_t>(n), ready_.size());
  return n > 0;
}

bool WaitSet::is_ready(dds_entity_t reader) const {
  const auto end = ready_.begin() + static_cast<std::ptrdiff_t>(ready_count_);
  return std::find(ready_.begin(), end, static_cast<dds_attach_t>(reader)) != end;
}

}  // namespace sfc::dds
