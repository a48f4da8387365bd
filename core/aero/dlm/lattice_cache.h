// What depends on a lattice's geometry alone, kept across DlmWing builds: its
// influence model (D0, line weights, kernel samples) and the LU factors of D(nu)
// and of D0.
// Fits that change only the modes (added masses, root springs), the flap
// effectiveness or nothing aerodynamic rebuild the same lattice at the same
// frequencies many times; the mode shapes enter only the normalwash and the load
// projection (dlm_forces.h). Bounded in bytes, least recently used out; thread-safe.
// A hit returns the very object a miss computed, so results are bit for bit those
// of a fresh build. A lattice bordered by an end plate keeps its bare wing's entries
// and adds its own border blocks and Schur factors (bordered_aic.h).
#pragma once

#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include <Eigen/Dense>

#include "core/aero/dlm/bordered_aic.h"
#include "core/aero/dlm/influence.h"
#include "core/aero/dlm/lattice.h"
#include "core/common/status.h"

namespace aeromu::dlm {

class LatticeCache {
 public:
  explicit LatticeCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}
  /// The process's cache (256 MiB unless SetMaxBytes; `aeromu-server --lattice-cache-mb`), used by DlmWing.
  static LatticeCache& Shared();
  static constexpr std::size_t kSharedDefaultBytes = std::size_t{256} << 20;

  /// A new bound; the least recently used entries go until the cache fits it.
  void SetMaxBytes(std::size_t max_bytes);
  std::size_t max_bytes() const;

  /// The cache key of a lattice: its geometry, flattened.
  static std::vector<double> Key(const Lattice& lattice);

  StatusOr<std::shared_ptr<const InfluenceModel>> Influence(const std::vector<double>& key, const Lattice& lattice);
  /// The LU factors of influence.Aic(nu); `influence` must be Influence(key, ...)'s.
  std::shared_ptr<const AicFactor> Factor(const std::vector<double>& key, const InfluenceModel& influence, double nu);

  /// The LU factors of the steady matrix D0, which `steady` gives on a miss (the
  /// lattice's SteadyAic(): a bordered lattice assembles it).
  std::shared_ptr<const SteadyAicFactor> SteadyFactor(const std::vector<double>& key,
                                                      const std::function<Eigen::MatrixXd()>& steady);

  /// A matrix of the lattice at nu that `make` computes on a miss (DlmWing's DOF-basis
  /// forces K(nu) and flap pressures; `key` names the lattice and whatever else it depends on).
  std::shared_ptr<const Eigen::MatrixXcd> DofForces(const std::vector<double>& key, double nu,
                                                    const std::function<Eigen::MatrixXcd()>& make);

  /// `lattice` (key `key`) as its first n boxes bordered by the rest; the base's
  /// D_ww and factors are Influence() and Factor() of the base lattice's key.
  StatusOr<std::shared_ptr<const BorderedInfluence>> Bordered(const std::vector<double>& key, const Lattice& lattice,
                                                              int n);
  /// The Schur factors at nu; `bordered` must be Bordered(key, ...)'s.
  std::shared_ptr<const BorderedFactor> BorderedFactorAt(const std::vector<double>& key,
                                                         const BorderedInfluence& bordered, double nu);

  std::size_t bytes() const;
  std::size_t entries() const;

 private:
  enum class Kind { kInfluence, kFactor, kSteadyFactor, kBordered, kBorderedFactor, kDofForces };
  struct Entry {
    Kind kind = Kind::kInfluence;  // says what `value` points to
    std::vector<double> geometry;  // the lattice, flattened: the key
    double nu = -1.0;              // of the factors
    std::shared_ptr<const void> value;
    std::size_t bytes = 0;
  };
  std::shared_ptr<const Entry> Find(Kind kind, const std::vector<double>& geometry, double nu);
  template <typename T>
  std::shared_ptr<const T> Lookup(Kind kind, const std::vector<double>& geometry, double nu) {
    const std::shared_ptr<const Entry> e = Find(kind, geometry, nu);
    return e ? std::static_pointer_cast<const T>(e->value) : nullptr;
  }
  /// Inserts `value` (of `kind`'s type) with its memory, `value_bytes` plus the key's.
  void Store(Kind kind, const std::vector<double>& geometry, double nu, std::shared_ptr<const void> value,
             std::size_t value_bytes);
  void Insert(std::shared_ptr<const Entry> e);

  std::size_t max_bytes_;  // Guarded by mu_.
  mutable std::mutex mu_;
  std::deque<std::shared_ptr<const Entry>> entries_;  // Guarded by mu_. Least recently used first.
  std::size_t bytes_ = 0;                             // Guarded by mu_.
};

}  // namespace aeromu::dlm
