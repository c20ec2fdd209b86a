#include "sfc/dds/waitset.hpp"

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
}

bool WaitSet::wait(std::chrono::milliseconds timeout) {
  const dds_return_t n = dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(timeout.count()));
  check(n, "dds_waitset_wait", "waitset");
  return n > 0;
}

}  // namespace sfc::dds
