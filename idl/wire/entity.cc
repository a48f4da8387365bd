#include "idl/wire/entity.h"

#include <string>

#include "idl/wire/dds_error.h"

namespace aeromu::wire {

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    Reset();
    handle_ = other.Release();
  }
  return *this;
}

void Entity::Reset() {
  if (handle_ <= 0) return;
  const dds_entity_t h = Release();
  const dds_return_t rc = dds_delete(h);
  if (rc < 0 && rc != DDS_RETCODE_BAD_PARAMETER && rc != DDS_RETCODE_ALREADY_DELETED &&
      rc != DDS_RETCODE_PRECONDITION_NOT_MET) {
    LogError(DdsStatus(rc, "dds_delete(" + std::to_string(h) + ")"));
  }
}

StatusOr<dds_entity_t> ParticipantOf(dds_entity_t entity) {
  const dds_entity_t p = dds_get_participant(entity);
  if (p < 0) return DdsStatus(p, "dds_get_participant");
  return p;
}

}  // namespace aeromu::wire
