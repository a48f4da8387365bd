// Mounted stores (WingStructure::mounted_stores): a mass on a spring-damper mount,
// one DOF z_s each. The mount's strain energy k (z_s - z_a)^2 / 2 and its damper's
// dissipation c (z_s' - z_a')^2 / 2 both act on the relative deflection
// z_s - z_a = d^T q of the free DOFs q, which is all the assembly and the modal
// damping need of a store. docs/physical-effects.md, "Mounted store".
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "core/structure/shape_functions.h"
#include "core/structure/sparse_eigensolver.h"
#include "core/structure/wing_structure.h"

namespace aeromu::structure {

/// k = m (2 pi f_m)^2 [N/m].
double MountStiffness(const MountedStore& store);
/// c = 2 zeta_m m (2 pi f_m) [N s/m].
double MountDampingCoefficient(const MountedStore& store);

/// The sparse vector d of store `s` on the mesh `node_y` with DOF numbering `dofs`:
/// (free DOF index, coefficient) pairs with z_s - z_a = sum d_i q_i.
std::vector<std::pair<int, double>> MountRelativeDeflection(const WingStructure& wing, const Eigen::VectorXd& node_y,
                                                            const DofMap& dofs, int s);

/// Each mode's mount deflection z_s - z_a of store `s`, d^T Phi (a row, one per column of Phi).
Eigen::RowVectorXd MountModalDeflection(const WingStructure& wing, const Eigen::VectorXd& node_y, const DofMap& dofs,
                                        int s, const Eigen::MatrixXd& Phi);

/// The mount dampers' share of each mode's damping ratio, c (d^T phi_j)^2 / (2 omega_j)
/// for mass-normalised phi_j: the diagonal of Phi^T C Phi over 2 omega (the classical
/// modal-damping approximation; the off-diagonal terms are dropped, which is exact to
/// first order in the damping for modes apart in frequency).
Eigen::VectorXd MountDamping(const WingStructure& wing, const Eigen::VectorXd& node_y, const DofMap& dofs,
                             const Eigen::MatrixXd& Phi, const Eigen::VectorXd& omega);

/// Makes the lowest `pairs` (M-normalised, ascending; WingStructure::KeptModes() of
/// them) the wing's lowest `wing.modes` modes plus each store's own mode. The store's
/// mode is the computed mode with the largest share of its strain energy in the mount,
/// k (d^T phi)^2 / omega^2, once that share passes 1/4. A store whose mount is stiffer
/// than the wing's next mode has no such mode among them: the count would let the wing's
/// next mode in, one the store-free model does not keep, so that a store fitted to data
/// could stand in for the model's modal truncation. For those stores the highest wing
/// modes are dropped and the stores' relative DOFs, M-orthogonal to the modes kept, are
/// solved on their own (Rayleigh-Ritz): the exact modes kept are eigenvectors, so the
/// Ritz vectors decouple from them and leave them exact. docs/physical-effects.md,
/// "Mounted store".
void KeepStoresOwnModes(const WingStructure& wing, const Eigen::VectorXd& node_y, const DofMap& dofs,
                        const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                        EigenPairs* pairs);

}  // namespace aeromu::structure
