// Aerodynamic influence coefficients of the doublet lattice at M = 0: the normalwash
// w_j / U at collocation point j per unit Delta Cp on box k, with every SpanImage of
// box k added. D(nu) = D0 + D1(nu) + D2(nu) (Albano & Rodden 1969; Rodden, Taylor &
// McIntosh 1998): D0 the steady horseshoe lattice, D1 / D2 the planar / nonplanar
// incremental kernels integrated along each doublet line by the quartic approximation.
//
// Everything that does not depend on the frequency is computed once in Create():
// D0, the line weights and the kernel sample points. Sample points repeat on regular
// lattices (relative positions of equal boxes), so the kernel is evaluated once per
// distinct (x0, r1) at each frequency.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "core/aero/dlm/kernel.h"
#include "core/aero/dlm/lattice.h"
#include "core/common/status.h"

namespace aeromu::dlm {

/// Boxes [begin, end) of a lattice.
struct BoxRange {
  int begin = 0, end = 0;
  int size() const { return end - begin; }
};

class InfluenceModel {
 public:
  /// `steady_only`: D0 alone (no incremental terms; Aic(nu) then needs nu = 0).
  static StatusOr<InfluenceModel> Create(const Lattice& lattice, bool steady_only = false);
  /// The block of D with the collocation points of `receivers` (rows) and the
  /// doublet lines of `senders` (columns): the entries Create gives, up to the
  /// rounding of the distinct-sample key (its quantum is 1e-11 of the whole
  /// lattice's extent in both).
  static StatusOr<InfluenceModel> CreateBlock(const Lattice& lattice, BoxRange receivers, BoxRange senders);

  /// D at nu = omega / U [1/m] (nu = 0: the steady lattice D0).
  Eigen::MatrixXcd Aic(double nu) const;
  const Eigen::MatrixXd& SteadyAic() const { return D0_; }
  int rows() const { return static_cast<int>(D0_.rows()); }
  int cols() const { return static_cast<int>(D0_.cols()); }
  int size() const { return rows(); }  ///< of a square (whole-lattice) model
  /// Memory held [bytes]: D0, the kernel terms and samples.
  std::size_t bytes() const;
  /// Distinct kernel sample points evaluated per frequency (for the docs' figures).
  int distinct_samples() const { return static_cast<int>(sample_x0_.size()); }

 private:
  struct Term {            // one kernel sample of one (receiver, sender image) pair
    std::int32_t entry;    // j + rows k (column-major index into D)
    std::int32_t sample;   // index into the distinct samples
    double c1;             // -(dx/8pi) T1 W1
  };
  struct NonplanarTerm {
    std::int32_t entry;
    std::int32_t sample;
    double c2;             // -(dx/8pi) T2 W2
  };
  static StatusOr<InfluenceModel> Build(const Lattice& lattice, BoxRange receivers, BoxRange senders,
                                        bool steady_only);
  bool steady_only_ = false;
  Eigen::MatrixXd D0_;
  std::vector<double> sample_x0_, sample_r1_;
  std::vector<char> sample_needs_q2_;
  std::vector<Term> terms_;
  std::vector<NonplanarTerm> nonplanar_terms_;
};

}  // namespace aeromu::dlm
