#include "core/aero/aero_table_cache.h"

#include <exception>
#include <future>
#include <utility>

namespace aeromu::aero {

using TablePtr = std::shared_ptr<const AeroTable>;

// One per key. `result` is shared by every caller of the key while it is built
// (in flight: in map_ but not in lru_) and afterwards (ready: in both).
struct AeroTableCache::Entry {
  std::shared_future<StatusOr<TablePtr>> result;
  bool ready = false;
  std::size_t bytes = 0;
  std::list<std::string>::iterator lru_pos;  // valid when ready
};

AeroTableCache::AeroTableCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}

StatusOr<TablePtr> AeroTableCache::GetOrBuild(const std::string& key,
                                              const std::function<StatusOr<AeroTable>()>& build) {
  std::promise<StatusOr<TablePtr>> promise;
  std::shared_ptr<Entry> mine;
  {
    std::unique_lock<std::mutex> lock(mu_);
    auto it = map_.find(key);
    if (it != map_.end()) {
      ++stats_.hits;  // ready, or in flight: either way this caller does not build
      std::shared_ptr<Entry> e = it->second;
      if (e->ready) {
        lru_.splice(lru_.begin(), lru_, e->lru_pos);
        return e->result.get();  // ready: does not block
      }
      std::shared_future<StatusOr<TablePtr>> f = e->result;
      lock.unlock();
      return f.get();  // waits for the single build
    }
    ++stats_.misses;
    mine = std::make_shared<Entry>();
    mine->result = promise.get_future().share();
    map_.emplace(key, mine);
  }

  // Build outside the lock; concurrent callers of the same key wait on the future.
  StatusOr<TablePtr> out = Internal("aero table cache: build did not run");
  try {
    StatusOr<AeroTable> built =
        build ? build() : StatusOr<AeroTable>(Internal("aero table cache: no build function"));
    if (built.ok()) {
      out = TablePtr(std::make_shared<const AeroTable>(std::move(built).value()));
    } else {
      out = built.status();
    }
  } catch (const std::exception& e) {
    out = Internal(std::string("aero table cache: build threw: ") + e.what());
  } catch (...) {
    out = Internal("aero table cache: build threw");
  }

  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = map_.find(key);
    const bool still_mine = it != map_.end() && it->second == mine;
    if (out.ok() && still_mine) {
      mine->ready = true;
      mine->bytes = (*out)->MemoryBytes();
      lru_.push_front(key);
      mine->lru_pos = lru_.begin();
      stats_.bytes += mine->bytes;
      ++stats_.entries;
      EvictLocked();
    } else if (still_mine) {
      map_.erase(it);  // failed builds are not cached: the next caller retries
    }
  }
  promise.set_value(out);
  return out;
}

void AeroTableCache::EvictLocked() {
  while (stats_.bytes > max_bytes_ && !lru_.empty()) {
    const std::string key = lru_.back();
    lru_.pop_back();
    auto it = map_.find(key);
    if (it != map_.end()) {
      stats_.bytes -= it->second->bytes;
      --stats_.entries;
      map_.erase(it);
    }
  }
}

AeroTableCache::Stats AeroTableCache::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return stats_;
}

}  // namespace aeromu::aero
