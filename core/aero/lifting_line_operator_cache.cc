#include "core/aero/lifting_line_operator_cache.h"

#include <utility>

namespace aeromu::aero {

LiftingLineOperatorCache::LiftingLineOperatorCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}

StatusOr<std::shared_ptr<const LiftingLineOperator>> LiftingLineOperatorCache::GetOrCreate(
    const LiftingLineSampling& sampling) {
  std::string key = sampling.WingKey();
  Ptr same_wing;  // cached for another end plate height: its plate-independent part is reused
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = map_.find(key);
    if (it != map_.end()) {
      lru_.splice(lru_.begin(), lru_, it->second.lru_pos);
      if (it->second.op->sampling().options.end_plate_height == sampling.options.end_plate_height) {
        ++stats_.hits;
        return it->second.op;
      }
      same_wing = it->second.op;
    }
    ++stats_.misses;
  }
  // Build outside the lock; failures are not cached.
  AEROMU_ASSIGN_OR_RETURN(LiftingLineOperator built, LiftingLineOperator::Create(sampling, same_wing.get()));
  Ptr op = std::make_shared<const LiftingLineOperator>(std::move(built));
  const std::size_t bytes = op->MemoryBytes() + 2 * key.size();
  std::lock_guard<std::mutex> lock(mu_);
  auto it = map_.find(key);
  if (it != map_.end()) {  // the newest plate height replaces the entry (a fit moves it)
    stats_.bytes -= it->second.bytes;
    it->second.op = op;
    it->second.bytes = bytes;
    stats_.bytes += bytes;
  } else {
    lru_.push_front(key);
    map_.emplace(std::move(key), Entry{op, bytes, lru_.begin()});
    stats_.bytes += bytes;
    ++stats_.entries;
  }
  EvictLocked();
  return op;
}

void LiftingLineOperatorCache::EvictLocked() {
  // Keep at least the newest entry, however large.
  while (stats_.bytes > max_bytes_ && lru_.size() > 1) {
    auto it = map_.find(lru_.back());
    lru_.pop_back();
    if (it == map_.end()) continue;
    stats_.bytes -= it->second.bytes;
    --stats_.entries;
    map_.erase(it);
  }
}

LiftingLineOperatorCache::Stats LiftingLineOperatorCache::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return stats_;
}

}  // namespace aeromu::aero
