#include "core/robust/mu/dg_scaling.h"

#include <cmath>
#include <complex>
#include <sstream>

namespace aeromu::mu {
namespace {

using cd = std::complex<double>;

bool HasG(const DgScaling& s) {
  for (const auto& g : s.g) {
    if (g.size() > 0) return true;
  }
  return false;
}

}  // namespace

DgScaling IdentityScaling(const BlockStructure& structure) {
  DgScaling s;
  for (const Block& b : structure.blocks()) {
    const int k = b.is_scalar_type() ? b.rows : 1;
    s.d.push_back(Eigen::MatrixXcd::Identity(k, k));
    s.g.push_back(b.type == BlockType::kRepeatedReal ? Eigen::MatrixXcd::Zero(b.rows, b.rows)
                                                     : Eigen::MatrixXcd());
  }
  return s;
}

Status ValidateScaling(const BlockStructure& structure, const DgScaling& scaling) {
  const int nb = structure.num_blocks();
  if (static_cast<int>(scaling.d.size()) != nb) {
    std::ostringstream os;
    os << "scaling.d: " << scaling.d.size() << " blocks given, the structure has " << nb;
    return InvalidArgument(os.str());
  }
  if (!scaling.g.empty() && static_cast<int>(scaling.g.size()) != nb) {
    std::ostringstream os;
    os << "scaling.g: " << scaling.g.size() << " blocks given, the structure has " << nb;
    return InvalidArgument(os.str());
  }
  for (int i = 0; i < nb; ++i) {
    const Block& b = structure.block(i);
    const int k = b.is_scalar_type() ? b.rows : 1;
    const Eigen::MatrixXcd& d = scaling.d[i];
    std::ostringstream where;
    where << "scaling.d[" << i << "]";
    if (d.rows() != k || d.cols() != k) {
      return InvalidArgument(where.str() + " has the wrong size");
    }
    if (!d.allFinite()) return InvalidArgument(where.str() + " is not finite");
    if ((d - d.adjoint()).norm() > 1e-10 * d.norm()) {
      return InvalidArgument(where.str() + " is not Hermitian");
    }
    Eigen::LLT<Eigen::MatrixXcd> llt(0.5 * (d + d.adjoint()));
    if (llt.info() != Eigen::Success) {
      return InvalidArgument(where.str() + " is not positive definite");
    }
    if (!scaling.g.empty()) {
      const Eigen::MatrixXcd& g = scaling.g[i];
      std::ostringstream gw;
      gw << "scaling.g[" << i << "]";
      if (b.type == BlockType::kRepeatedReal) {
        if (g.size() == 0) continue;  // zero G block
        if (g.rows() != b.rows || g.cols() != b.rows) {
          return InvalidArgument(gw.str() + " has the wrong size");
        }
        if (!g.allFinite()) return InvalidArgument(gw.str() + " is not finite");
        if ((g - g.adjoint()).norm() > 1e-10 * (1.0 + g.norm())) {
          return InvalidArgument(gw.str() + " is not Hermitian");
        }
      } else if (g.size() != 0) {
        return InvalidArgument(gw.str() + " must be empty: G scales only real blocks");
      }
    }
  }
  return Status::Ok();
}

Eigen::MatrixXcd ApplyDScaling(const Eigen::MatrixXcd& m, const BlockStructure& structure,
                               const DgScaling& scaling) {
  Eigen::MatrixXcd a = m;
  for (int i = 0; i < structure.num_blocks(); ++i) {
    const Block& b = structure.block(i);
    const int ro = structure.row_offset(i);
    const int co = structure.col_offset(i);
    if (b.is_scalar_type()) {
      const Eigen::MatrixXcd d = 0.5 * (scaling.d[i] + scaling.d[i].adjoint());
      a.middleRows(ro, b.cols) = d * a.middleRows(ro, b.cols);
      // Right-multiplication by D^{-1}: X D^{-1} = (D^{-1} X^H)^H (D Hermitian).
      Eigen::LLT<Eigen::MatrixXcd> llt(d);
      Eigen::MatrixXcd cols = a.middleCols(co, b.rows);
      a.middleCols(co, b.rows) = llt.solve(cols.adjoint()).adjoint();
    } else {
      const double d = scaling.d[i](0, 0).real();
      a.middleRows(ro, b.cols) *= d;
      a.middleCols(co, b.rows) /= d;
    }
  }
  return a;
}

StatusOr<double> CertifiedUpperBound(const Eigen::MatrixXcd& m, const BlockStructure& structure,
                                     const DgScaling& scaling) {
  AEROMU_RETURN_IF_ERROR(structure.ValidateMatrix(m));
  AEROMU_RETURN_IF_ERROR(ValidateScaling(structure, scaling));
  const Eigen::MatrixXcd a = ApplyDScaling(m, structure, scaling);
  if (!HasG(scaling)) {
    Eigen::BDCSVD<Eigen::MatrixXcd> svd(a);
    return svd.singularValues().size() ? svd.singularValues()(0) : 0.0;
  }
  // X = Ghat A with Ghat_i = D_i^{-1} G_i D_i^{-1} on the real blocks.
  Eigen::MatrixXcd x = Eigen::MatrixXcd::Zero(m.cols(), m.cols());
  for (int i = 0; i < structure.num_blocks(); ++i) {
    const Block& b = structure.block(i);
    if (b.type != BlockType::kRepeatedReal || scaling.g[i].size() == 0) continue;
    const Eigen::MatrixXcd d = 0.5 * (scaling.d[i] + scaling.d[i].adjoint());
    Eigen::LLT<Eigen::MatrixXcd> llt(d);
    const Eigen::MatrixXcd g = 0.5 * (scaling.g[i] + scaling.g[i].adjoint());
    const Eigen::MatrixXcd ghat = llt.solve(llt.solve(g).adjoint()).adjoint();
    x.middleRows(structure.col_offset(i), b.rows) = ghat * a.middleRows(structure.row_offset(i), b.rows);
  }
  Eigen::MatrixXcd h = a.adjoint() * a + cd(0, 1) * (x - x.adjoint());
  h = 0.5 * (h + h.adjoint()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(h, Eigen::EigenvaluesOnly);
  const double lmax = es.eigenvalues().size() ? es.eigenvalues().maxCoeff() : 0.0;
  return std::sqrt(std::max(0.0, lmax));
}

}  // namespace aeromu::mu
