// The virtual tunnel's measurement chain against analytic results: FFT convention,
// servo linear response, von Karman normalisation, H1 / coherence without noise
// (leakage bias only), Bendat-Piersol random error with white output noise, and the
// linear phase of a pure delay.
#include <cmath>
#include <cstdio>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "tools/tunnel/chain/actuator_sim.h"
#include "tools/tunnel/chain/excitation.h"
#include "tools/tunnel/chain/measurement_chain.h"
#include "tools/tunnel/chain/real_fft.h"
#include "tools/tunnel/chain/turbulence.h"
#include "tools/tunnel/chain/welch.h"

namespace aeromu::tunnel {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(RealFft, ConventionAndRoundTrip) {
  const int n = 64;
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = std::cos(2 * kPi * 3 * i / n + 0.3);
  RealFft fft(n);
  const std::vector<cd> X = fft.Forward(x);
  // cos(wt + phi) = Re e^{i(wt + phi)}: bin 3 carries (N/2) e^{+i phi}.
  EXPECT_NEAR(std::abs(X[3] - std::polar(n / 2.0, 0.3)), 0.0, 1e-12);
  const std::vector<double> y = fft.Inverse(X);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(y[i], x[i], 1e-14);
}

TEST(Excitation, LevelAndBand) {
  Random rng(7);
  ExcitationOptions o;
  o.f_lo_hz = 1.0;
  o.f_hi_hz = 10.0;
  o.rms_rad = 0.03;
  const int n = 8192;
  const double fs = 100.0;
  auto x = MakeExcitation(n, fs, o, rng);
  ASSERT_TRUE(x.ok()) << x.status();
  double ss = 0.0;
  for (double v : *x) ss += v * v;
  EXPECT_NEAR(std::sqrt(ss / n), 0.03, 1e-12);
  const std::vector<cd> X = RealFft(n).Forward(*x);
  for (size_t k = 0; k < X.size(); ++k) {
    const double f = k * fs / n;
    if (f < 1.0 - 1e-9 || f > 10.0 + 1e-9) {
      EXPECT_LT(std::abs(X[k]), 1e-12) << f;
    }
  }
}

// A linear run of the servo model: delta/u equals w_n^2/(w_n^2 - w^2 + 2 i zeta w_n w)
// e^{-i w d} (its definition) to the RK4 / interpolation error and the Welch leakage
// error of the short impulse response.
TEST(ActuatorSim, LinearRegimeMatchesSecondOrderWithDelay) {
  Random rng(3);
  const double fs = 400.0;
  const int seg = 4096, n = 16 * seg;
  ExcitationOptions ex;
  ex.f_lo_hz = 0.5;
  ex.f_hi_hz = 20.0;
  auto u = MakeExcitation(n, fs, ex, rng);
  ASSERT_TRUE(u.ok());
  ActuatorSimOptions a;
  a.natural_frequency_hz = 12.0;
  a.damping_ratio = 0.6;
  a.delay_s = 0.004;
  auto d = SimulateActuator(*u, fs, a);
  ASSERT_TRUE(d.ok()) << d.status();
  WelchOptions w;
  w.segment = seg;
  w.averages = 29;
  std::vector<double> u2(u->begin() + seg, u->end()), d2(d->begin() + seg, d->end());
  auto r = EstimateH1(u2, {d2}, fs, w);
  ASSERT_TRUE(r.ok()) << r.status();
  const double wn = 2 * kPi * 12.0;
  double worst = 0.0;
  for (size_t k = 0; k < r->frequency_hz.size(); ++k) {
    const double f = r->frequency_hz[k];
    if (f < 1.0 || f > 19.0) continue;
    const double om = 2 * kPi * f;
    const cd h = wn * wn / cd(wn * wn - om * om, 2 * 0.6 * wn * om) * std::polar(1.0, -om * 0.004);
    // Within the Welch leakage error its coherence predicts (no noise here).
    const double g2 = r->coherence(0, k);
    EXPECT_GT(g2, 0.9995) << f;
    worst = std::max(worst, std::abs(r->H(0, k) / h - 1.0) / (5 * std::sqrt((1 - g2) / (2 * g2 * 29)) + 1e-4));
  }
  EXPECT_LT(worst, 1.0);
}

TEST(ActuatorSim, RateLimitAndBacklash) {
  const double fs = 400.0;
  const int n = 4000;
  std::vector<double> u(n);
  for (int i = 0; i < n; ++i) u[i] = 0.1 * std::sin(2 * kPi * 5.0 * i / fs);  // 5 Hz, 0.1 rad: rate 3.1 rad/s
  ActuatorSimOptions a;
  a.natural_frequency_hz = 40.0;
  a.rate_limit_rad_s = 1.0;
  auto d = SimulateActuator(u, fs, a);
  ASSERT_TRUE(d.ok());
  double max_rate = 0.0, max_d = 0.0;
  for (int i = n / 2; i < n; ++i) {
    max_rate = std::max(max_rate, std::abs((*d)[i] - (*d)[i - 1]) * fs);
    max_d = std::max(max_d, std::abs((*d)[i]));
  }
  EXPECT_LE(max_rate, 1.0 + 1e-9);
  // A rate-limited servo at its limit traces a triangle of slope R: amplitude R/(4 f).
  EXPECT_NEAR(max_d, 1.0 / (4 * 5.0), 0.005);

  // Pure backlash on a slow sine: output amplitude A - b/2.
  ActuatorSimOptions b;
  b.backlash_rad = 0.02;
  for (int i = 0; i < n; ++i) u[i] = 0.1 * std::sin(2 * kPi * 0.5 * i / fs);
  auto e = SimulateActuator(u, fs, b);
  ASSERT_TRUE(e.ok());
  double hi = -1, lo = 1;
  for (int i = n / 2; i < n; ++i) hi = std::max(hi, (*e)[i]), lo = std::min(lo, (*e)[i]);
  EXPECT_NEAR(hi, 0.09, 1e-4);
  EXPECT_NEAR(lo, -0.09, 1e-4);
}

TEST(Turbulence, VonKarmanIntegratesToVariance) {
  TurbulenceOptions o;
  o.intensity = 0.01;
  o.length_scale_m = 0.4;
  const double u = 12.0;
  // Trapezoid on a log grid from 1e-6 to 1e6 Hz; the tail ~ f^{-5/3} is integrated analytically.
  double s = 0.0, f0 = 1e-6;
  const int steps = 200000;
  const double r = std::pow(1e12, 1.0 / steps);
  for (int i = 0; i < steps; ++i) {
    const double f1 = f0 * r;
    s += 0.5 * (VonKarmanVerticalPsd(f0, u, o) + VonKarmanVerticalPsd(f1, u, o)) * (f1 - f0);
    f0 = f1;
  }
  s += VonKarmanVerticalPsd(f0, u, o) * f0 / (2.0 / 3.0);
  const double sigma2 = std::pow(0.01 * u, 2);
  EXPECT_NEAR(s / sigma2, 1.0, 1e-3);
}

TEST(Turbulence, ColouredNoiseHasThePsd) {
  Random rng(11);
  const int n = 1 << 16;
  const double fs = 100.0;
  auto flat = [](double f) { return (f > 2.0 && f < 12.0) ? 3e-4 : 0.0; };  // var = 3e-3
  const std::vector<cd> X = ColouredNoiseSpectrum(n, fs, flat, rng);
  const std::vector<double> x = RealFft(n).Inverse(X);
  double ss = 0.0;
  for (double v : x) ss += v * v;
  EXPECT_NEAR(ss / n / 3e-3, 1.0, 0.03);  // sampling error of ~6500 lines
}

// A single-mode plant y/delta = g / (1 - r^2 + 2 i zeta r), r = f / f_n.
PlantFunction Sdof(double fn, double zeta, double gain, int sensors) {
  return [=](double f) -> StatusOr<PlantResponse> {
    const double r = f / fn;
    PlantResponse h;
    h.flap = Eigen::VectorXcd::Constant(sensors, gain / cd(1 - r * r, 2 * zeta * r));
    h.gust = Eigen::VectorXcd::Zero(sensors);
    return h;
  };
}

ChainOptions QuietChain() {
  ChainOptions o;
  o.camera.frame_rate_hz = 100.0;
  o.welch.segment = 2048;
  o.welch.averages = 29;
  o.excitation.f_lo_hz = 0.3;
  o.excitation.f_hi_hz = 20.0;
  return o;
}

// Power spectral window |W(nu)|^2 of the periodic Hann window of L samples at fs.
double HannKernel(double nu, int L, double fs) {
  cd W = 0.0;
  for (int n = 0; n < L; ++n) {
    const double w = 0.5 - 0.5 * std::cos(2 * kPi * n / L);
    W += w * std::polar(1.0, -2 * kPi * nu * n / fs);
  }
  return std::norm(W);
}

// Random error of H1 predicted by the coherence (Bendat & Piersol).
double SigmaBp(double g2, int N) { return std::sqrt((1 - g2) / (2 * g2 * N)); }

// No noise, no nonlinearity: H1 = H_true up to the window's leakage. Away from the
// peak the leakage error is the small random part the coherence itself predicts; at
// the peak the bias equals the expected H1 of an independent formulation, the
// true H smoothed by the Hann spectral window over the record's lines,
//   E[H1](f) = sum_j |W(f - nu_j)|^2 H(nu_j) / sum_j |W(f - nu_j)|^2,
// and is about -(1/3)(B_e/B_r)^2 (Bendat & Piersol's resonance bias; B_r = 2 zeta f_n,
// B_e = 2 df for Hann: the window's spectral second moment is 1/(3 T^2) = B_e^2/12).
TEST(MeasurementChain, NoiseFreeH1IsTheTruthWithinLeakageBias) {
  const double fn = 5.0, zeta = 0.03, gain = 1e-3;
  ChainOptions o = QuietChain();
  auto plant = Sdof(fn, zeta, gain, 2);
  auto r = RunChain(plant, 2, 10.0, o, 42);
  ASSERT_TRUE(r.ok()) << r.status();
  const WelchResult& w = r->welch;
  auto H = [&](double f) { return (*plant(f)).flap(0); };
  const double Br = 2 * zeta * fn;
  double worst_far = 0.0, min_coh = 1.0;
  size_t kpeak = 0;
  for (size_t k = 0; k < w.frequency_hz.size(); ++k) {
    const double f = w.frequency_hz[k];
    if (std::abs(f - fn) < std::abs(w.frequency_hz[kpeak] - fn)) kpeak = k;
    if (f < 1.0 || f > 15.0 || std::abs(f - fn) < 10 * Br) continue;
    const double e = std::abs(w.H(0, k) / H(f) - 1.0);
    worst_far = std::max(worst_far, e / (5 * SigmaBp(w.coherence(0, k), w.averages) + 1e-4));
    min_coh = std::min(min_coh, w.coherence(0, k));
  }
  EXPECT_LT(worst_far, 1.0);
  EXPECT_GT(min_coh, 0.999);
  // Expected H1 at the peak line from the record's lines (spacing fs / record length).
  const double fp = w.frequency_hz[kpeak];
  const double record_df = o.camera.frame_rate_hz / r->frames;
  cd num = 0.0;
  double den = 0.0;
  for (double nu = fp - 40 * w.df_hz; nu <= fp + 40 * w.df_hz; nu += record_df) {
    const double K = HannKernel(fp - nu, o.welch.segment, o.camera.frame_rate_hz);
    num += K * H(nu);
    den += K;
  }
  const cd expected = num / den;
  const double bias = std::abs(expected / H(fp) - 1.0);
  const double bp = 4 * w.df_hz * w.df_hz / (3 * Br * Br);
  EXPECT_NEAR(bias / bp, 1.0, 0.4) << "bias " << bias << " B&P " << bp;
  std::printf("peak bias %.4f (B&P %.4f), H1 vs expected %.4f\n", bias, bp, std::abs(w.H(0, kpeak) / expected - 1.0));
  EXPECT_LT(std::abs(w.H(0, kpeak) / expected - 1.0), 5 * SigmaBp(w.coherence(0, kpeak), w.averages) + 2e-3)
      << "H1 " << w.H(0, kpeak) << " expected " << expected << " truth " << H(fp);
}

// White camera noise on a flat plant: the scatter of H1 over many lines follows
// sigma = sqrt((1 - g2)/(2 g2 N)) (relative, per real / imaginary part of H1/H), with g2
// the true coherence; 50 % overlapped Hann segments are not quite independent
// (variance x ~1.06), hence the tolerance.
TEST(MeasurementChain, RandomErrorFollowsBendatPiersol) {
  ChainOptions o = QuietChain();
  o.excitation.f_lo_hz = 0.0;
  o.excitation.f_hi_hz = 49.0;  // white command up to the camera's Nyquist
  o.camera.noise_std_m = 2e-6;
  const double gain = 1e-4;  // y = 1e-4 m/rad * delta, command 0.02 rad rms: signal 2e-6 m rms
  PlantFunction flat = [&](double) -> StatusOr<PlantResponse> {
    return PlantResponse{Eigen::VectorXcd::Constant(4, gain), Eigen::VectorXcd::Zero(4)};
  };
  o.response_cap_hz = 200.0;
  auto r = RunChain(flat, 4, 10.0, o, 9);
  ASSERT_TRUE(r.ok()) << r.status();
  const WelchResult& w = r->welch;
  // Signal and noise are both white over the band: SNR = (gain*rms)^2 / noise^2 per line.
  const double snr = std::pow(gain * o.excitation.rms_rad, 2) / std::pow(2e-6, 2) * (50.0 / 49.0);
  const double g2 = snr / (1 + snr);
  const double sigma = std::sqrt((1 - g2) / (2 * g2 * w.averages));
  double s2 = 0.0, c = 0.0, coh = 0.0;
  int m = 0;
  for (int j = 0; j < 4; ++j) {
    for (size_t k = 0; k < w.frequency_hz.size(); ++k) {
      const double f = w.frequency_hz[k];
      if (f < 2.0 || f > 45.0) continue;
      const cd e = w.H(j, k) / gain - 1.0;
      s2 += e.real() * e.real() + e.imag() * e.imag();
      c += e.real();
      coh += w.coherence(j, k);
      m += 2;
    }
  }
  const double observed = std::sqrt(s2 / m);
  std::printf("B&P sigma %.5f observed %.5f\n", sigma, observed);
  EXPECT_NEAR(observed / sigma, 1.03, 0.12) << "sigma " << sigma << " observed " << observed;
  EXPECT_NEAR(c / (m / 2), 0.0, 4 * sigma / std::sqrt(m / 2.0));  // H1 unbiased by output noise
  EXPECT_NEAR(coh / (m / 2), g2, 0.03);
}

// A pure output delay tau (camera latency) is a phase -2 pi f tau, linear in f, and
// leaves the magnitude alone.
TEST(MeasurementChain, PureDelayGivesLinearPhase) {
  ChainOptions o = QuietChain();
  o.camera.latency_s = 0.012;
  PlantFunction flat = [](double) -> StatusOr<PlantResponse> {
    return PlantResponse{Eigen::VectorXcd::Constant(1, 1e-3), Eigen::VectorXcd::Zero(1)};
  };
  o.response_cap_hz = 200.0;
  auto r = RunChain(flat, 1, 10.0, o, 5);
  ASSERT_TRUE(r.ok()) << r.status();
  const WelchResult& w = r->welch;
  double sxy = 0, sxx = 0, worst_mag = 0;
  for (size_t k = 0; k < w.frequency_hz.size(); ++k) {
    const double f = w.frequency_hz[k];
    if (f < 1.0 || f > 15.0) continue;
    const double ph = std::arg(w.H(0, k) / std::polar(1.0, -2 * kPi * f * 0.012));
    EXPECT_LT(std::abs(ph), 2e-3) << f;
    sxy += f * std::arg(w.H(0, k) * std::polar(1.0, 2 * kPi * f * 0.010));  // unwrap near the truth
    sxx += f * f;
    worst_mag = std::max(worst_mag, std::abs(std::abs(w.H(0, k)) / 1e-3 - 1));
  }
  EXPECT_NEAR(-sxy / sxx / (2 * kPi), 0.002, 2e-5);  // residual slope after removing 10 ms
  EXPECT_LT(worst_mag, 2e-3);
}

// The camera's calibration K (gains and cross-talk) is linear: H1 with K is K times
// H1 without it, line by line (same seed, noise free: to rounding), and near the truth
// K H (the leakage of the f-proportional plant aside, 1e-2).
TEST(MeasurementChain, SensorCalibrationMixesTheReadings) {
  ChainOptions o = QuietChain();
  o.response_cap_hz = 200.0;
  PlantFunction two = [](double f) -> StatusOr<PlantResponse> {
    Eigen::VectorXcd h(2);
    h << 1e-3, cd(0.0, 2e-4 * f);
    return PlantResponse{h, Eigen::VectorXcd::Zero(2)};
  };
  auto plain = RunChain(two, 2, 10.0, o, 5);
  const Eigen::MatrixXd K = (Eigen::MatrixXd(2, 2) << 1.2, 0.05, -0.1, 0.85).finished();
  o.sensor_calibration = K;
  auto r = RunChain(two, 2, 10.0, o, 5);
  ASSERT_TRUE(r.ok() && plain.ok()) << r.status();
  const WelchResult& w = r->welch;
  int lines = 0;
  for (size_t k = 0; k < w.frequency_hz.size(); ++k) {
    const double f = w.frequency_hz[k];
    if (f < 1.0 || f > 15.0) continue;
    const Eigen::VectorXcd mixed = K * plain->welch.H.col(static_cast<Eigen::Index>(k));
    const Eigen::VectorXcd truth = K * (*two(f)).flap;
    for (int s = 0; s < 2; ++s) {
      EXPECT_LT(std::abs(w.H(s, k) - mixed(s)), 1e-9 * std::abs(mixed(s))) << f << " sensor " << s;
      EXPECT_LT(std::abs(w.H(s, k) / truth(s) - 1.0), 1e-2) << f << " sensor " << s;
    }
    ++lines;
  }
  EXPECT_GT(lines, 20);
  o.sensor_calibration = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_FALSE(RunChain(two, 2, 10.0, o, 5).ok());
}

// A camera clock fast by eps: frame n is taken at n T (1 + eps), a delay growing over the
// record; the Welch estimate sees its mean over the analysed frames, eps * t_mid, where
// t_mid is the middle of the analysed record (after the lead-in).
TEST(MeasurementChain, ClockDriftIsTheMeanAccumulatedDelay) {
  ChainOptions o = QuietChain();
  o.camera.drift_ppm = 40.0;
  PlantFunction flat = [](double) -> StatusOr<PlantResponse> {
    return PlantResponse{Eigen::VectorXcd::Constant(1, 1e-3), Eigen::VectorXcd::Zero(1)};
  };
  o.response_cap_hz = 200.0;
  auto r = RunChain(flat, 1, 10.0, o, 8);
  ASSERT_TRUE(r.ok()) << r.status();
  const WelchResult& w = r->welch;
  const double T = 1.0 / o.camera.frame_rate_hz;
  const int lead = r->frames - o.welch.RecordLength();
  const double t_mid = (lead + 0.5 * (o.welch.RecordLength() - 1)) * T;
  double sxy = 0, sxx = 0;
  for (size_t k = 0; k < w.frequency_hz.size(); ++k) {
    const double f = w.frequency_hz[k];
    if (f < 0.5 || f > 10.0) continue;
    sxy += f * std::arg(w.H(0, k));
    sxx += f * f;
  }
  const double delay = -sxy / sxx / (2 * kPi);
  EXPECT_NEAR(delay / (40e-6 * t_mid), 1.0, 0.01) << "delay " << delay << " s";
}

}  // namespace
}  // namespace aeromu::tunnel
