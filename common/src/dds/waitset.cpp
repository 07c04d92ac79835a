#include "fsnav/common/dds/waitset.hpp"

#include "fsnav/common/dds/sample.hpp"

namespace fsnav::dds {

namespace {
constexpr dds_attach_t kGuardIndex = -1;
}

WaitSet::WaitSet(const Participant& participant)
    : waitset_(check(dds_create_waitset(participant.handle()), "dds_create_waitset")),
      guard_(check(dds_create_guardcondition(participant.handle()), "dds_create_guardcondition")) {
  check(dds_waitset_attach(waitset_.handle(), guard_.handle(), kGuardIndex), "dds_waitset_attach");
}

void WaitSet::attach(dds_entity_t reader, std::function<void()> handler) {
  Entity condition(check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition"));
  const auto index = static_cast<dds_attach_t>(attachments_.size());
  check(dds_waitset_attach(waitset_.handle(), condition.handle(), index), "dds_waitset_attach");
  attachments_.push_back(Attachment{std::move(condition), std::move(handler)});
}

int WaitSet::dispatch(std::chrono::milliseconds timeout) {
  std::vector<dds_attach_t> ready(attachments_.size() + 1);
  const dds_return_t n = dds_waitset_wait(waitset_.handle(), ready.data(), ready.size(), DDS_MSECS(timeout.count()));
  int ran = 0;
  for (dds_return_t i = 0; i < n; ++i) {
    if (ready[i] == kGuardIndex) {
      bool triggered = false;
      dds_take_guardcondition(guard_.handle(), &triggered);
      continue;
    }
    attachments_[static_cast<size_t>(ready[i])].handler();
    ++ran;
  }
  return ran;
}

void WaitSet::wake() { dds_set_guardcondition(guard_.handle(), true); }

}  // namespace fsnav::dds
