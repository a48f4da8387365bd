// D and G scaling matrices that certify an upper bound of mu, and the exact
// evaluation of the bound they certify.
//
// Complex blocks (Packard & Doyle 1993, Automatica 29(1):71-109, Sec. 6):
//   mu(M) <= sigma_max(D_r M D_c^{-1}) for every D commuting with Delta.
// Mixed real/complex blocks (Fan, Tits & Doyle 1991, IEEE TAC 36(1):25-38;
// the D^2, G convention of SLICOT AB13MD):
//   mu(M) <= beta if M^H D_r^2 M + j (G M - M^H G^H) - beta^2 D_c^2 <= 0,
// i.e. beta^2 = lambda_max(A^H A + j (Ghat A - A^H Ghat^H)) with
// A = D_r M D_c^{-1} and Ghat = D_c^{-1} G D_r^{-1}.
// D_r (on the rows of M) is blkdiag(D_i or d_i I_{c_i}); D_c (on the columns)
// is blkdiag(D_i or d_i I_{r_i}).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "core/common/status.h"
#include "core/robust/mu/block_structure.h"

namespace aeromu::mu {

/// One matrix per block of the structure.
struct DgScaling {
  /// Repeated (complex or real) scalar block i: a Hermitian positive-definite
  /// r_i x r_i D_i. Full block: a 1x1 matrix holding the positive scalar d_i.
  std::vector<Eigen::MatrixXcd> d;
  /// Repeated real block i: a Hermitian r_i x r_i G_i. Other blocks: 0x0.
  /// Empty vector = no G scaling (G = 0).
  std::vector<Eigen::MatrixXcd> g;
};

/// Identity D, zero G for `structure`.
DgScaling IdentityScaling(const BlockStructure& structure);

/// Checks sizes, Hermitian symmetry and positive definiteness of the D
/// blocks (kInvalidArgument naming the block otherwise).
Status ValidateScaling(const BlockStructure& structure, const DgScaling& scaling);

/// The upper bound certified by `scaling`, recomputed from scratch:
/// sigma_max(D_r M D_c^{-1}) without G, else
/// sqrt(max(0, lambda_max(A^H A + j(Ghat A - A^H Ghat^H)))).
StatusOr<double> CertifiedUpperBound(const Eigen::MatrixXcd& m, const BlockStructure& structure,
                                     const DgScaling& scaling);

/// D_r M D_c^{-1} for validated D blocks.
Eigen::MatrixXcd ApplyDScaling(const Eigen::MatrixXcd& m, const BlockStructure& structure,
                               const DgScaling& scaling);

}  // namespace aeromu::mu
