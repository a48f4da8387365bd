// In-memory cache of aerodynamic tables keyed by a hash of the model content,
// bounded in bytes (least recently used entries are evicted). Thread-safe: the
// server's workers share one instance; core itself starts no threads.
#pragma once

#include <cstddef>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "core/aero/aero_table.h"
#include "core/common/status.h"

namespace aeromu::aero {

class AeroTableCache {
 public:
  struct Stats {
    std::size_t hits = 0;
    std::size_t misses = 0;
    std::size_t entries = 0;
    std::size_t bytes = 0;
  };

  explicit AeroTableCache(std::size_t max_bytes = std::size_t{512} << 20);

  /// The table cached under `key`, or the one `build` makes (then cached).
  /// Concurrent callers with the same key wait for a single build.
  StatusOr<std::shared_ptr<const AeroTable>> GetOrBuild(
      const std::string& key, const std::function<StatusOr<AeroTable>()>& build);

  Stats stats() const;

 private:
  struct Entry;
  void EvictLocked();

  const std::size_t max_bytes_;
  mutable std::mutex mu_;
  std::list<std::string> lru_;                                // Guarded by mu_. Front = newest.
  std::unordered_map<std::string, std::shared_ptr<Entry>> map_;  // Guarded by mu_.
  Stats stats_;                                               // Guarded by mu_.
};

}  // namespace aeromu::aero
