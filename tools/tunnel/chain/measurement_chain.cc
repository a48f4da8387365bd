#include "tools/tunnel/chain/measurement_chain.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "tools/tunnel/chain/random.h"
#include "tools/tunnel/chain/real_fft.h"

namespace aeromu::tunnel {

Status ChainOptions::Validate() const {
  if (oversampling < 1 || oversampling > 64)
    return InvalidArgument("chain oversampling = " + std::to_string(oversampling) + ": must be in [1, 64]");
  if (!(lead_in_s >= 0.0)) return InvalidArgument("chain lead_in_s must be >= 0");
  AEROMU_RETURN_IF_ERROR(camera.Validate());
  const double fs = oversampling * camera.frame_rate_hz;
  if (!(response_cap_hz > 0.0 && response_cap_hz <= 0.5 * fs)) {
    std::ostringstream os;
    os << "chain response_cap_hz = " << response_cap_hz << ": must be in (0, " << 0.5 * fs << "]";
    return InvalidArgument(os.str());
  }
  AEROMU_RETURN_IF_ERROR(excitation.Validate(camera.frame_rate_hz));
  AEROMU_RETURN_IF_ERROR(actuator.Validate());
  AEROMU_RETURN_IF_ERROR(turbulence.Validate());
  return welch.Validate();
}

namespace {

double Rms(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return x.empty() ? 0.0 : std::sqrt(s / x.size());
}

}  // namespace

StatusOr<ChainResult> RunChain(const PlantFunction& plant, int sensors, double u,
                               const ChainOptions& o, std::uint64_t seed) {
  AEROMU_RETURN_IF_ERROR(o.Validate());
  if (!(u > 0.0)) return InvalidArgument("chain: speed_m_s must be > 0");
  const int R = o.oversampling;
  const double fs_cam = o.camera.frame_rate_hz, fs = R * fs_cam;
  // Record: Welch frames after a lead-in, rounded up to whole segments (a multisine
  // period is one segment; FFT sizes stay smooth).
  const int seg = o.welch.segment;
  const int need = o.welch.RecordLength() + static_cast<int>(std::ceil(o.lead_in_s * fs_cam));
  const int frames = ((need + seg - 1) / seg) * seg;
  const int lead = frames - o.welch.RecordLength();
  const int n = frames * R;

  ExcitationOptions ex = o.excitation;
  ex.period_samples = seg * R;
  Random rng_cmd(MixSeed(seed, 1)), rng_turb(MixSeed(seed, 2));
  AEROMU_ASSIGN_OR_RETURN(std::vector<double> cmd, MakeExcitation(n, fs, ex, rng_cmd));
  AEROMU_ASSIGN_OR_RETURN(std::vector<double> delta, SimulateActuator(cmd, fs, o.actuator));

  RealFft fft(n);
  const std::vector<cd> D = fft.Forward(delta);
  std::vector<cd> G(D.size(), cd(0.0, 0.0));
  if (o.turbulence.intensity > 0.0) {
    // alpha_g = w_g / u, the gust angle the plant's gust column is per.
    G = ColouredNoiseSpectrum(n, fs, [&](double f) { return VonKarmanVerticalPsd(f, u, o.turbulence) / (u * u); },
                              rng_turb);
  }
  const double df = fs / n;
  std::vector<std::vector<cd>> Y(static_cast<size_t>(sensors), std::vector<cd>(D.size(), cd(0.0, 0.0)));
  const double taper_lo = 0.85 * o.response_cap_hz;
  for (size_t k = 1; k < D.size(); ++k) {
    const double f = k * df;
    if (f > o.response_cap_hz) break;
    const double taper =
        f <= taper_lo ? 1.0
                      : 0.5 + 0.5 * std::cos(std::numbers::pi * (f - taper_lo) / (o.response_cap_hz - taper_lo));
    AEROMU_ASSIGN_OR_RETURN(const PlantResponse h, plant(f));
    if (h.flap.size() != sensors || (o.turbulence.intensity > 0.0 && h.gust.size() != sensors))
      return Internal("chain: the plant returned the wrong number of sensors");
    for (int s = 0; s < sensors; ++s) {
      cd y = h.flap(s) * D[k];
      if (o.turbulence.intensity > 0.0) y += h.gust(s) * G[k];
      Y[s][k] = taper * y;
    }
  }
  if (o.sensor_calibration.size() != 0) {
    if (o.sensor_calibration.rows() != sensors || o.sensor_calibration.cols() != sensors)
      return InvalidArgument("chain: sensor_calibration must be sensors x sensors");
    const std::vector<std::vector<cd>> Z = Y;
    for (int s = 0; s < sensors; ++s)
      for (size_t k = 0; k < D.size(); ++k) {
        cd v = 0.0;
        for (int t = 0; t < sensors; ++t) v += o.sensor_calibration(s, t) * Z[t][k];
        Y[s][k] = v;
      }
  }
  ChainResult out;
  out.frames = frames;
  out.command_rms_rad = Rms(cmd);
  out.delta_rms_rad = Rms(delta);
  std::vector<double> u_log(static_cast<size_t>(o.welch.RecordLength()));
  for (size_t i = 0; i < u_log.size(); ++i) u_log[i] = cmd[(lead + i) * static_cast<size_t>(R)];
  std::vector<std::vector<double>> y_log(static_cast<size_t>(sensors));
  for (int s = 0; s < sensors; ++s) {
    out.deflection_rms_m.push_back(Rms(fft.Inverse(Y[s])));
    Random rng_cam(MixSeed(seed, 100 + s));
    AEROMU_ASSIGN_OR_RETURN(std::vector<double> frames_s, SampleCamera(Y[s], n, fs, frames, o.camera, rng_cam));
    y_log[s].assign(frames_s.begin() + lead, frames_s.end());
  }
  AEROMU_ASSIGN_OR_RETURN(out.welch, EstimateH1(u_log, y_log, fs_cam, o.welch));
  return out;
}

}  // namespace aeromu::tunnel
