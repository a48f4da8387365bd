// The classical 2-DOF pitch-plunge typical section (Hodges & Pierce,
// "Introduction to Structural Dynamics and Aeroelasticity", CUP 2002, §5.4)
// put in the modal form of Eq. (1) with Theodorsen aerodynamics per unit span,
// so that it runs through the same p-k and determinant solvers as a wing.
#pragma once

#include "core/aeroelastic/aeroelastic_system.h"

namespace aeromu::aeroelastic {

/// Nondimensional section parameters (Hodges & Pierce notation).
struct TypicalSection {
  double b = 1.0;          ///< Semichord [m].
  double a = -0.2;         ///< Elastic axis (x_ea - x_mid)/b.
  double x_theta = 0.1;    ///< Centre of mass aft of the elastic axis, per b.
  double mu = 20.0;        ///< Mass ratio m / (pi rho b^2).
  double r2 = 0.24;        ///< (radius of gyration about the EA / b)^2.
  double sigma = 0.4;      ///< omega_h / omega_theta.
  double omega_theta = 100.0;  ///< Uncoupled pitch frequency [rad/s].
  double density = 1.225;  ///< [kg/m^3]
  double zeta = 0.0;
};

/// Modal system of the section (unit span): M, K of (w, theta), their modes,
/// A(k) = Phi^T Abar_2x2(k) Phi from theodorsen.h's SectionLoads.
StatusOr<AeroelasticSystem> MakeTypicalSectionSystem(const TypicalSection& section);

}  // namespace aeromu::aeroelastic
