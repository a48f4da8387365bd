// Global sparse stiffness and mass matrices of the beam model (docs/references.md, Beam element and modal model):
// clamped root DOFs removed; a root slope or twist held by a rotational spring
// (structure.root_bending_stiffness / root_torsion_stiffness) stays a DOF with
// the spring on its diagonal of K.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "core/structure/shape_functions.h"
#include "core/structure/wing_structure.h"

namespace aeromu::structure {

struct BeamModel {
  /// Node positions, root (i = 0) to tip; uniform elements.
  Eigen::VectorXd node_y;
  /// Free DOF order: node i = 1..n, [w_i, w'_i, theta_i] at 3(i-1)+{0,1,2}, then
  /// the spring-held root slope / twist, then the mounted stores (DofMap).
  DofMap dofs;
  Eigen::SparseMatrix<double> K;
  Eigen::SparseMatrix<double> M;
  int num_dofs() const { return static_cast<int>(K.rows()); }
};

/// The DOF numbering of `wing` on `elements` elements (root springs free the root slope / twist).
DofMap DofMapFor(const WingStructure& wing, int elements);

/// `elements` equal elements on [0, semispan].
Eigen::VectorXd UniformMesh(double semispan, int elements);

/// Assembles K and M of a wing that passed Validate(): distributed beam
/// properties plus the point masses, each placed at its exact (y, x) through the
/// element shape functions (not lumped to a node), and the mounted stores: each
/// store's mass on its own DOF, its mount spring between it and the wing (mounted_store.h).
BeamModel AssembleBeamModel(const WingStructure& wing);

}  // namespace aeromu::structure
