#include "idl/wire/waitset.h"

#include <string>

#include "idl/wire/dds_error.h"

namespace aeromu::wire {

StatusOr<GuardCondition> GuardCondition::Create(const Participant& participant) {
  const dds_entity_t h = dds_create_guardcondition(participant.handle());
  if (h < 0) return DdsStatus(h, "GuardCondition::Create: dds_create_guardcondition");
  return GuardCondition(h);
}

Status GuardCondition::Trigger() {
  return DdsStatus(dds_set_guardcondition(handle(), true), "GuardCondition::Trigger");
}

StatusOr<bool> GuardCondition::TakeTriggered() {
  bool triggered = false;
  const dds_return_t rc = dds_take_guardcondition(handle(), &triggered);
  if (rc < 0) return DdsStatus(rc, "GuardCondition::TakeTriggered");
  return triggered;
}

StatusOr<ReadCondition> ReadCondition::Create(const Entity& reader, uint32_t mask) {
  const dds_entity_t h = dds_create_readcondition(reader.handle(), mask);
  if (h < 0) return DdsStatus(h, "ReadCondition::Create: dds_create_readcondition");
  return ReadCondition(h);
}

StatusOr<WaitSet> WaitSet::Create(const Participant& participant) {
  const dds_entity_t h = dds_create_waitset(participant.handle());
  if (h < 0) return DdsStatus(h, "WaitSet::Create: dds_create_waitset");
  return WaitSet(h);
}

Status WaitSet::Attach(const Entity& condition, intptr_t token) {
  AEROMU_RETURN_IF_ERROR(
      DdsStatus(dds_waitset_attach(handle(), condition.handle(), token), "WaitSet::Attach"));
  ++attached_;
  return Status::Ok();
}

Status WaitSet::Detach(const Entity& condition) {
  AEROMU_RETURN_IF_ERROR(DdsStatus(dds_waitset_detach(handle(), condition.handle()), "WaitSet::Detach"));
  if (attached_ > 0) --attached_;
  return Status::Ok();
}

StatusOr<std::vector<intptr_t>> WaitSet::Wait(std::chrono::nanoseconds timeout) {
  std::vector<dds_attach_t> triggered(attached_ > 0 ? attached_ : 1);
  const dds_return_t n =
      dds_waitset_wait(handle(), triggered.data(), triggered.size(), timeout.count() > 0 ? timeout.count() : 0);
  if (n < 0) return DdsStatus(n, "WaitSet::Wait");
  std::vector<intptr_t> tokens;
  const size_t count = std::min(static_cast<size_t>(n), triggered.size());
  tokens.reserve(count);
  for (size_t i = 0; i < count; ++i) tokens.push_back(static_cast<intptr_t>(triggered[i]));
  return tokens;
}

namespace internal {

StatusOr<uint32_t> MatchedCount(dds_entity_t entity, bool is_writer) {
  if (is_writer) {
    dds_publication_matched_status_t st;
    const dds_return_t rc = dds_get_publication_matched_status(entity, &st);
    if (rc < 0) return DdsStatus(rc, "dds_get_publication_matched_status");
    return st.current_count;
  }
  dds_subscription_matched_status_t st;
  const dds_return_t rc = dds_get_subscription_matched_status(entity, &st);
  if (rc < 0) return DdsStatus(rc, "dds_get_subscription_matched_status");
  return st.current_count;
}

Status WaitForMatch(dds_entity_t entity, bool is_writer, uint32_t count,
                    std::chrono::nanoseconds timeout, const char* what) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const uint32_t status_bit = is_writer ? DDS_PUBLICATION_MATCHED_STATUS : DDS_SUBSCRIPTION_MATCHED_STATUS;
  AEROMU_ASSIGN_OR_RETURN(dds_entity_t participant, ParticipantOf(entity));
  uint32_t old_mask = 0;
  AEROMU_RETURN_IF_ERROR(DdsStatus(dds_get_status_mask(entity, &old_mask), what));
  AEROMU_RETURN_IF_ERROR(DdsStatus(dds_set_status_mask(entity, old_mask | status_bit), what));
  const dds_entity_t ws = dds_create_waitset(participant);
  if (ws < 0) {
    (void)dds_set_status_mask(entity, old_mask);
    return DdsStatus(ws, what);
  }
  Status result = DdsStatus(dds_waitset_attach(ws, entity, 0), what);
  uint32_t current = 0;
  // Bounded: every iteration waits at most the remaining time and the loop ends at the deadline.
  while (result.ok()) {
    StatusOr<uint32_t> matched = MatchedCount(entity, is_writer);
    if (!matched.ok()) {
      result = matched.status();
      break;
    }
    current = *matched;
    if (current >= count) break;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      result = Status(StatusCode::kDeadlineExceeded,
                      std::string(what) + ": " + std::to_string(current) + " of " +
                          std::to_string(count) + " peers matched within " +
                          std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count()) +
                          " ms");
      break;
    }
    const dds_return_t rc = dds_waitset_wait(ws, nullptr, 0, (deadline - now).count());
    if (rc < 0) result = DdsStatus(rc, what);
  }
  (void)dds_delete(ws);
  (void)dds_set_status_mask(entity, old_mask);
  return result;
}

}  // namespace internal
}  // namespace aeromu::wire
