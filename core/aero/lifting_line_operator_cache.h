// A bounded, thread-safe cache of lifting-line operators (lifting_line_operator.h),
// keyed by every input of the operator but the end plate's height
// (LiftingLineSampling::WingKey: planform samples, b_ref, k, options; not the modes).
// A fit that rebuilds the modal model at every step (diagnosis: root springs, point
// masses, flap effectiveness) then rebuilds only the mode-dependent part of the
// aerodynamic table; a fit of the end plate's height only the plate's wake and the
// collocation LU. The key is compared in full, not only its hash, and the height
// exactly, so a hit is always the operator a fresh build would make. One entry per
// WingKey (with the last few heights asked for); least recently used entries are
// evicted beyond max_bytes.
#pragma once

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/aero/lifting_line_operator.h"
#include "core/common/status.h"

namespace aeromu::aero {

class LiftingLineOperatorCache {
 public:
  struct Stats {
    std::size_t hits = 0;
    std::size_t misses = 0;
    std::size_t entries = 0;
    std::size_t bytes = 0;
  };

  explicit LiftingLineOperatorCache(std::size_t max_bytes = std::size_t{64} << 20);

  /// The operator of `sampling`, cached or made (then cached). Concurrent misses
  /// of one key may both build it (same result); one copy is kept. A miss that
  /// differs from an entry only in the plate height counts as a miss.
  StatusOr<std::shared_ptr<const LiftingLineOperator>> GetOrCreate(const LiftingLineSampling& sampling);

  Stats stats() const;

 private:
  using Ptr = std::shared_ptr<const LiftingLineOperator>;
  static constexpr std::size_t kHeightsPerWing = 4;
  struct Entry {
    std::vector<Ptr> ops;   // one per end plate height, newest first, at most kHeightsPerWing
    std::size_t bytes = 0;  // the operators (each with the shared wing part) and the key (held twice)
    std::list<std::string>::iterator lru_pos;
  };
  void EvictLocked();

  const std::size_t max_bytes_;
  mutable std::mutex mu_;
  std::list<std::string> lru_;                      // Guarded by mu_. Front = newest.
  std::unordered_map<std::string, Entry> map_;      // Guarded by mu_.
  Stats stats_;                                     // Guarded by mu_.
};

}  // namespace aeromu::aero
