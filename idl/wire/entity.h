// Entity: the move-only owner of one dds_entity_t, base of every wire wrapper.
#pragma once

#include <dds/dds.h>

#include "core/common/status.h"

namespace aeromu::wire {

/// Owns a Cyclone entity handle and dds_delete()s it on destruction.
///
/// Deleting a parent in Cyclone deletes its children, so a child wrapper may
/// outlive its entity: the destructor then gets BAD_PARAMETER/ALREADY_DELETED
/// (or PRECONDITION_NOT_MET once the library has shut down) and ignores it.
/// Other failures go to the LogHook (dds_error.h); nothing throws.
/// Cyclone handles are random 31-bit numbers, so a stale handle is not reused
/// by a new entity in practice.
class Entity {
 public:
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(other.Release()) {}
  Entity& operator=(Entity&& other) noexcept;
  ~Entity() { Reset(); }

  /// The raw handle (0 once moved from or reset), for C calls not wrapped here.
  dds_entity_t handle() const { return handle_; }
  bool valid() const { return handle_ > 0; }

  /// Deletes the entity now (and, in Cyclone, all its children).
  void Reset();

 protected:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  dds_entity_t Release() noexcept {
    dds_entity_t h = handle_;
    handle_ = 0;
    return h;
  }

 private:
  dds_entity_t handle_ = 0;
};

/// The participant that owns `entity` (for creating helper entities).
StatusOr<dds_entity_t> ParticipantOf(dds_entity_t entity);

}  // namespace aeromu::wire
