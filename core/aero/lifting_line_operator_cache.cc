#include "core/aero/lifting_line_operator_cache.h"

#include <utility>

namespace aeromu::aero {

LiftingLineOperatorCache::LiftingLineOperatorCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}

StatusOr<std::shared_ptr<const LiftingLineOperator>> LiftingLineOperatorCache::GetOrCreate(
    const LiftingLineSampling& sampling) {
  std::string key = sampling.WingKey();
  const double height = sampling.options.end_plate_height;
  Ptr same_wing;  // cached for another end plate height: its plate-independent part is reused
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = map_.find(key);
    if (it != map_.end()) {
      lru_.splice(lru_.begin(), lru_, it->second.lru_pos);
      for (const Ptr& op : it->second.ops)
        if (op->sampling().options.end_plate_height == height) {
          ++stats_.hits;
          return op;
        }
      same_wing = it->second.ops.front();
    }
    ++stats_.misses;
  }
  // Build outside the lock; failures are not cached.
  AEROMU_ASSIGN_OR_RETURN(LiftingLineOperator built, LiftingLineOperator::Create(sampling, same_wing.get()));
  Ptr op = std::make_shared<const LiftingLineOperator>(std::move(built));
  const std::size_t bytes = op->MemoryBytes();
  std::lock_guard<std::mutex> lock(mu_);
  auto it = map_.find(key);
  if (it == map_.end()) {
    lru_.push_front(key);
    it = map_.emplace(std::move(key), Entry{{}, 2 * lru_.front().size(), lru_.begin()}).first;
    stats_.bytes += it->second.bytes;
    ++stats_.entries;
  }
  Entry& entry = it->second;
  for (const Ptr& cached : entry.ops)
    if (cached->sampling().options.end_plate_height == height) return cached;  // built meanwhile
  // Newest first; a fit of the plate height revisits its last few heights (trial step,
  // then the Jacobian at the accepted point).
  entry.ops.insert(entry.ops.begin(), op);
  entry.bytes += bytes;
  stats_.bytes += bytes;
  if (entry.ops.size() > kHeightsPerWing) {
    const std::size_t old = entry.ops.back()->MemoryBytes();
    entry.ops.pop_back();
    entry.bytes -= old;
    stats_.bytes -= old;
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
