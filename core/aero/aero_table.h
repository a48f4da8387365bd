// Tabulated aerodynamic frequency responses over reduced frequency, built once
// per model and interpolated (the paper: "computed for a discrete set of reduced
// frequencies, from which intermediate values are obtained by interpolation").
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/aero/aero_settings.h"
#include "core/aero/generalized_forces.h"
#include "core/common/status.h"
#include "core/structure/modal_model.h"
#include "core/structure/wing_structure.h"

namespace aeromu::aero {

class LiftingLineOperatorCache;  // lifting_line_operator_cache.h

/// Runs body(0) .. body(n-1), in any order and possibly concurrently (core starts no
/// threads: the server passes its workers; empty = serial).
using ParallelFor = std::function<void(int n, const std::function<void(int)>& body)>;

class AeroTable {
 public:
  /// Tabulates A(ik), a(ik) (and, for the lifting line, the decomposition of
  /// Eqs. (6)-(7)) on a k-grid over [0, k_max]; k_max = max(settings.k_max, k_max_at_least).
  /// The doublet lattice's grid points (one influence matrix and LU each) go through
  /// `parallel_for` when given. The lifting line takes the mode-independent part of
  /// every grid point from `operators` when given (lifting_line_operator_cache.h;
  /// the same table bit for bit, much faster when only the modes changed).
  static StatusOr<AeroTable> Build(const structure::WingStructure& wing,
                                   const structure::ModalModel& modal,
                                   const AeroSettings& settings,
                                   double k_max_at_least = 0.0,
                                   const ParallelFor& parallel_for = {},
                                   LiftingLineOperatorCache* operators = nullptr);

  /// Interpolated A, a at 0 <= k <= k_max; kOutOfRange outside the table.
  StatusOr<GeneralizedForces> Evaluate(double k) const;
  /// Interpolated decomposition (lifting line only; kFailedPrecondition for strip).
  /// Evaluate(k) equals EvaluateDecomposition(k)->Assemble() to round-off.
  StatusOr<CirculationDecomposition> EvaluateDecomposition(double k) const;

  Theory theory() const;
  double b_ref() const;   ///< Reference semichord [m].
  double k_max() const;
  int num_modes() const;
  const std::vector<double>& k_grid() const;
  std::size_t MemoryBytes() const;  ///< Approximate heap use, for the cache bound.

  AeroTable(AeroTable&&) noexcept;
  AeroTable& operator=(AeroTable&&) noexcept;
  ~AeroTable();

 private:
  struct Impl;
  explicit AeroTable(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace aeromu::aero
