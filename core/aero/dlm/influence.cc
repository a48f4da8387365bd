#include "core/aero/dlm/influence.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <unordered_map>

#include "core/aero/dlm/line_weights.h"
#include "core/aero/dlm/steady_vlm.h"

namespace aeromu::dlm {
namespace {

constexpr double kInv8Pi = 0.125 / std::numbers::pi;

struct KeyHash {
  std::size_t operator()(const std::pair<long long, long long>& k) const {
    return std::hash<long long>()(k.first * 1000003LL) ^ std::hash<long long>()(k.second);
  }
};

}  // namespace

StatusOr<InfluenceModel> InfluenceModel::Create(const Lattice& lattice, bool steady_only) {
  const int N = static_cast<int>(lattice.boxes.size());
  return Build(lattice, {0, N}, {0, N}, steady_only);
}

StatusOr<InfluenceModel> InfluenceModel::CreateBlock(const Lattice& lattice, BoxRange receivers, BoxRange senders) {
  return Build(lattice, receivers, senders, false);
}

StatusOr<InfluenceModel> InfluenceModel::Build(const Lattice& lattice, BoxRange receivers, BoxRange senders,
                                               bool steady_only) {
  const int N = static_cast<int>(lattice.boxes.size());
  if (N < 1) return InvalidArgument("doublet lattice: no boxes");
  for (const BoxRange& r : {receivers, senders})
    if (r.begin < 0 || r.end > N || r.size() < 1) {
      std::ostringstream os;
      os << "doublet lattice: box range [" << r.begin << ", " << r.end << ") is not inside the " << N << " boxes";
      return InvalidArgument(os.str());
    }
  const long long R = receivers.size(), S = senders.size();
  if (!steady_only && R * S * (1 + static_cast<long long>(lattice.images.size())) * kLineSamples > 200000000LL) {
    std::ostringstream os;
    os << "doublet lattice: " << N << " boxes are too many (memory of the influence terms)";
    return InvalidArgument(os.str());
  }
  double extent = 0.0;
  for (const Box& b : lattice.boxes) {
    if (!(b.chord > 0.0) || !(b.area > 0.0) || !((b.B - b.A).norm() > 0.0))
      return InvalidArgument("doublet lattice: a box has no chord, area or line length");
    extent = std::max({extent, b.colloc.cwiseAbs().maxCoeff(), b.A.cwiseAbs().maxCoeff(),
                       b.B.cwiseAbs().maxCoeff()});
  }
  for (const SpanImage& im : lattice.images) extent = std::max(extent, std::abs(im.shift_y));
  const double h = 1e-11 * extent;  // quantum of the distinct-sample key

  InfluenceModel m;
  m.D0_ = Eigen::MatrixXd::Zero(R, S);
  std::unordered_map<std::pair<long long, long long>, std::int32_t, KeyHash> index;
  auto sample_of = [&](double x0, double r1, bool q2) {
    const std::pair<long long, long long> key(std::llround(x0 / h), std::llround(r1 / h));
    auto [it, added] = index.try_emplace(key, static_cast<std::int32_t>(m.sample_x0_.size()));
    if (added) {
      m.sample_x0_.push_back(key.first * h);
      m.sample_r1_.push_back(key.second * h);
      m.sample_needs_q2_.push_back(0);
    }
    if (q2) m.sample_needs_q2_[it->second] = 1;
    return it->second;
  };

  std::vector<SpanImage> all{{1.0, 0.0}};
  all.insert(all.end(), lattice.images.begin(), lattice.images.end());
  m.steady_only_ = steady_only;
  if (!steady_only) m.terms_.reserve(static_cast<std::size_t>(R * S) * all.size() * kLineSamples);
  for (int k = senders.begin; k < senders.end; ++k) {
    for (const SpanImage& im : all) {
      const Box s = (im.sign_y == 1.0 && im.shift_y == 0.0) ? lattice.boxes[k] : ImageOf(lattice.boxes[k], im);
      const Eigen::Vector3d mid = 0.5 * (s.A + s.B);
      const Eigen::Vector3d AB = s.B - s.A;
      const Eigen::Vector3d span_dir(0.0, AB.y(), AB.z());
      const double e = 0.5 * span_dir.norm();            // half-length in the y-z plane
      const Eigen::Vector3d ns = s.normal;
      // The kernel gives the downwash (kernel.h): minus the normalwash along n_r.
      const double dx8 = -s.chord * kInv8Pi;
      for (int j = receivers.begin; j < receivers.end; ++j) {
        const Box& r = lattice.boxes[j];
        const Eigen::Vector3d& P = r.colloc;
        const int jl = j - receivers.begin, kl = k - senders.begin;
        m.D0_(jl, kl) += 0.5 * s.chord * r.normal.dot(HorseshoeVelocity(P, s.A, s.B));
        if (steady_only) continue;
        const Eigen::Vector3d d = P - mid;
        const double ybar = d.dot(span_dir) / (2.0 * e);
        const double zbar = d.dot(ns);
        const LineWeights w = ComputeLineWeights(e, ybar, zbar);
        const double T1 = r.normal.dot(ns);
        const bool nonplanar = w.w2[0] != 0.0 || w.w2[2] != 0.0 || w.w2[4] != 0.0;
        const std::int32_t entry = static_cast<std::int32_t>(jl + R * kl);
        for (int i = 0; i < kLineSamples; ++i) {
          const Eigen::Vector3d Q = mid + (0.5 * kLineSampleS[i]) * AB;
          const double x0 = P.x() - Q.x();
          const double y0 = P.y() - Q.y(), z0 = P.z() - Q.z();
          const double r1 = std::hypot(y0, z0);
          double T2 = 0.0;
          if (nonplanar) {
            const Eigen::Vector3d r0(0.0, y0, z0);
            T2 = r0.dot(r.normal) * r0.dot(ns);
          }
          const bool q2 = nonplanar && T2 != 0.0;
          const std::int32_t si = sample_of(x0, r1, q2);
          if (T1 != 0.0) m.terms_.push_back({entry, si, dx8 * T1 * w.w1[i]});
          if (q2) m.nonplanar_terms_.push_back({entry, si, dx8 * T2 * w.w2[i]});
        }
      }
    }
  }
  return m;
}

std::size_t InfluenceModel::bytes() const {
  return static_cast<std::size_t>(D0_.size()) * sizeof(double) + terms_.size() * sizeof(Term) +
         nonplanar_terms_.size() * sizeof(NonplanarTerm) + sample_x0_.size() * (2 * sizeof(double) + 1);
}

Eigen::MatrixXcd InfluenceModel::Aic(double nu) const {
  Eigen::MatrixXcd D = D0_.cast<cd>();
  if (nu == 0.0 || steady_only_) return D;
  const std::size_t S = sample_x0_.size();
  std::vector<cd> q1(S), q2(S);
  for (std::size_t i = 0; i < S; ++i) {
    const IncrementalKernel ik = ComputeIncrementalKernel(sample_x0_[i], sample_r1_[i], nu, sample_needs_q2_[i] != 0);
    q1[i] = ik.Q1;
    q2[i] = ik.Q2;
  }
  cd* out = D.data();
  for (const Term& t : terms_) out[t.entry] += t.c1 * q1[t.sample];
  for (const NonplanarTerm& t : nonplanar_terms_) out[t.entry] += t.c2 * q2[t.sample];
  return D;
}

}  // namespace aeromu::dlm
