// Shared fixtures for the robust-analysis tests: the bundled KTH lab wing with
// lifting-line aerodynamics, and a directly perturbed copy of it (Eq. 8 applied
// to the decomposition, independent of the LFT).
#pragma once

#include <cstdlib>
#include <string>

#include <Eigen/Dense>

#include "core/aeroelastic/wing_system.h"
#include "core/io/model_file.h"
#include "core/robust/uncertainty_model.h"

namespace aeromu::robust::testing {

inline const aeroelastic::WingSystem& KthLiftingLine() {
  static const aeroelastic::WingSystem ws = [] {
    auto m = io::ReadModelFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml");
    if (!m.ok()) std::abort();
    aeroelastic::WingSystemOptions o;
    o.theory = aero::Theory::kLiftingLine;
    o.min_speed_m_s = 4.0;
    auto ws = aeroelastic::BuildWingSystem(*m, io::ModelContentHash(*m), nullptr, o);
    if (!ws.ok()) std::abort();
    return *ws;
  }();
  return ws;
}

/// The system with gamma~_mn = gamma_mn (1 + alpha w_mn delta_j) (Eq. 8), built by
/// re-assembling A and a from the perturbed coefficients (Eqs. 6-7).
inline aeroelastic::AeroelasticSystem PerturbedSystem(const aeroelastic::AeroelasticSystem& nominal,
                                                      const UncertaintyModel& unc,
                                                      const Eigen::VectorXcd& delta) {
  aeroelastic::AeroelasticSystem s = nominal;
  const auto decomposition = nominal.decomposition;
  s.aero = [decomposition, unc, delta](double k) -> StatusOr<aero::GeneralizedForces> {
    AEROMU_ASSIGN_OR_RETURN(const aero::CirculationDecomposition d, decomposition(k));
    Eigen::MatrixXcd gamma = d.gamma;
    for (int c = 0; c < static_cast<int>(unc.coefficients.size()); ++c) {
      const UncertainCoefficient& co = unc.coefficients[c];
      gamma(co.m, co.n) = d.gamma(co.m, co.n) * (1.0 + unc.AlphaAt(k) * co.weight * delta(unc.ParameterOf(c)));
    }
    return d.Assemble(gamma);
  };
  s.decomposition = nullptr;
  return s;
}

}  // namespace aeromu::robust::testing
