#include "core/structure/quadrature.h"

#include <array>
#include <cmath>

namespace aeromu::structure {
namespace {

// 4-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun, Table 25.4).
constexpr std::array<double, 4> kNodes = {-0.861136311594052575, -0.339981043584856265,
                                          0.339981043584856265, 0.861136311594052575};
constexpr std::array<double, 4> kWeights = {0.347854845137453857, 0.652145154862546143,
                                            0.652145154862546143, 0.347854845137453857};

void AddPiece(double a, double b, std::vector<QuadraturePoint>& out) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  for (int k = 0; k < 4; ++k) out.push_back({mid + half * kNodes[k], half * kWeights[k]});
}

}  // namespace

std::vector<QuadraturePoint> SpanQuadrature(const std::vector<Station>& stations, double a, double b) {
  std::vector<QuadraturePoint> out;
  if (!(b > a)) return out;
  // Ignore breaks closer than round-off to an end: they would only add empty pieces.
  const double eps = 1e-12 * (b - a);
  double start = a;
  for (const Station& s : stations) {
    if (s.y > start + eps && s.y < b - eps) {
      AddPiece(start, s.y, out);
      start = s.y;
    }
  }
  AddPiece(start, b, out);
  return out;
}

}  // namespace aeromu::structure
