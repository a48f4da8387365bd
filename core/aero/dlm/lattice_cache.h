// What depends on a lattice's geometry alone, kept across DlmWing builds: its
// influence model (D0, line weights, kernel samples) and the LU factors of D(nu).
// Fits that change only the modes (added masses, root springs), the flap
// effectiveness or nothing aerodynamic rebuild the same lattice at the same
// frequencies many times; the mode shapes enter only the normalwash and the load
// projection (dlm_forces.h). Bounded in bytes, first in first out; thread-safe.
// A hit returns the very object a miss computed, so results are bit for bit those
// of a fresh build.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include <Eigen/Dense>

#include "core/aero/dlm/influence.h"
#include "core/aero/dlm/lattice.h"
#include "core/common/status.h"

namespace aeromu::dlm {

using AicFactor = Eigen::PartialPivLU<Eigen::MatrixXcd>;

class LatticeCache {
 public:
  explicit LatticeCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}
  /// The process's cache (256 MiB), used by DlmWing.
  static LatticeCache& Shared();

  /// The cache key of a lattice: its geometry, flattened.
  static std::vector<double> Key(const Lattice& lattice);

  StatusOr<std::shared_ptr<const InfluenceModel>> Influence(const std::vector<double>& key, const Lattice& lattice);
  /// The LU factors of influence.Aic(nu); `influence` must be Influence(key, ...)'s.
  std::shared_ptr<const AicFactor> Factor(const std::vector<double>& key, const InfluenceModel& influence, double nu);

  std::size_t bytes() const;
  std::size_t entries() const;

 private:
  struct Entry {
    std::vector<double> geometry;  // the lattice, flattened: the key
    double nu = -1.0;              // < 0: the influence model
    std::shared_ptr<const InfluenceModel> influence;
    std::shared_ptr<const AicFactor> factor;
    std::size_t bytes = 0;
  };
  std::shared_ptr<const Entry> Find(const std::vector<double>& geometry, double nu) const;
  void Insert(std::shared_ptr<const Entry> e);

  const std::size_t max_bytes_;
  mutable std::mutex mu_;
  std::deque<std::shared_ptr<const Entry>> entries_;  // Guarded by mu_. Oldest first.
  std::size_t bytes_ = 0;                             // Guarded by mu_.
};

}  // namespace aeromu::dlm
