#include "core/diagnosis/diagnose.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "core/aeroelastic/pk_method.h"
#include "core/diagnosis/partner_score.h"
#include "core/robust/mu_validation.h"
#include "core/robust/uncertainty_model.h"

namespace aeromu::diagnosis {

namespace {

std::string Fmt(double v, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

struct HeldOutMetrics {
  double chi2 = 0.0, db_rms = 0.0, deg_rms = 0.0, one_minus_frac = 0.0;
};

HeldOutMetrics Metrics(const DataSet& d, const std::vector<std::complex<double>>& m) {
  HeldOutMetrics h;
  int n = 0;
  std::map<int, std::array<double, 4>> frac;  // per (speed*1000 + row): cross re, im, |d|^2, |m|^2
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    const DataPoint& p = d.points[i];
    if (!d.held_out[p.speed]) continue;
    h.chi2 += std::norm(p.g - m[i]) / (p.sigma * p.sigma);
    const std::complex<double> R = p.g / m[i];
    h.db_rms += std::pow(20 * std::log10(std::abs(R)), 2);
    h.deg_rms += std::pow(std::arg(R) * 180 / std::numbers::pi, 2);
    auto& f = frac[p.speed * 1000 + p.sensor_row];
    const std::complex<double> c = std::conj(p.g) * m[i];
    f[0] += c.real();
    f[1] += c.imag();
    f[2] += std::norm(p.g);
    f[3] += std::norm(m[i]);
    ++n;
  }
  if (n == 0) return h;
  h.chi2 /= n;
  h.db_rms = std::sqrt(h.db_rms / n);
  h.deg_rms = std::sqrt(h.deg_rms / n);
  for (const auto& [k, f] : frac) h.one_minus_frac += 1.0 - (f[0] * f[0] + f[1] * f[1]) / std::max(f[2] * f[3], 1e-300);
  h.one_minus_frac /= static_cast<double>(frac.size());
  return h;
}

FlutterPoint Flutter(const aeroelastic::AeroelasticSystem& s, const std::vector<double>& speeds) {
  FlutterPoint fp;
  auto pk = aeroelastic::SolvePk(s, speeds);
  if (!pk.ok()) {
    fp.error = "the p-k failed: " + pk.status().message();
    return fp;
  }
  if (const aeroelastic::FlutterCrossing* c = aeroelastic::FirstFlutterOnset(*pk)) {
    fp.found = true;
    fp.speed_m_s = c->speed_m_s;
    fp.frequency_hz = c->frequency_hz;
  }
  return fp;
}

double LookElsewhere(const std::map<int, double>& by_fit, int i) {
  const auto it = by_fit.find(i);
  return it == by_fit.end() ? 0.0 : it->second;
}

// The lifting line's circulation terms (an end plate adds one).
int NumCirculationTerms(const aeroelastic::WingModel& m) {
  return m.aero.terms + (m.aero.end_plate_height_m > 0.0 ? 1 : 0);
}

// alpha_required of Eq. (13) (paper's uncertainty, alpha = 1) on a thinned set of held-out points.
std::optional<double> AlphaRequired(const aeroelastic::AeroelasticSystem& s, const aeroelastic::WingModel& m,
                                    const DataSet& d, int max_points) {
  if (max_points <= 0) return std::nullopt;
  std::vector<robust::MeasuredFrf> pts;
  int held = 0;
  for (const DataPoint& p : d.points) held += d.held_out[p.speed];
  const int stride = std::max(1, held / max_points);
  int k = 0;
  for (const DataPoint& p : d.points)
    if (d.held_out[p.speed] && (k++ % stride) == 0)
      pts.push_back({d.speeds_m_s[p.speed], d.frequency_hz[p.speed][p.line], p.sensor_row, p.g, p.coherence});
  if (pts.empty()) return std::nullopt;
  auto unc = robust::ParseUncertainty("paper", s.num_modes(), NumCirculationTerms(m));
  if (!unc.ok()) return std::nullopt;
  // Without circulation coefficients (dlm, strip): the paper's modes, method-independent.
  if (!s.decomposition) unc->structure = robust::UncertaintyStructure::kModalParticipation;
  auto r = robust::ComputeMuVal(s, *unc, pts);
  if (!r.ok() || !std::isfinite(r->alpha_required)) return std::nullopt;
  return r->alpha_required;
}

double Threshold(const DiagnosisOptions& o, const Hypothesis& h) {
  double d = 0.0;
  for (Effect e : h.effects) {
    const auto i = static_cast<std::size_t>(e);
    d += o.effect_threshold + (i < o.effect_threshold_extra.size() ? o.effect_threshold_extra[i] : 0.0);
  }
  return d;
}

void ForEach(const aero::ParallelFor& pf, int n, const std::function<void(int)>& body) {
  if (pf) {
    pf(n, body);
  } else {
    for (int i = 0; i < n; ++i) body(i);
  }
}

}  // namespace

StatusOr<DiagnosisSetup> SetUpDiagnosis(const aeroelastic::WingModel& model,
                                        const std::vector<io::MeasuredFrfRow>& rows, const DiagnosisOptions& o,
                                        const std::string& source) {
  DiagnosisSetup s;
  s.model = model;
  std::vector<std::string> sensors;
  for (const auto& sensor : model.structure.sensors) sensors.push_back(sensor.name);
  AEROMU_ASSIGN_OR_RETURN(DataSet data, BuildDataSet(rows, sensors, o.data, source));
  s.data = std::make_shared<const DataSet>(std::move(data));
  const DataSet& d = *s.data;
  ForwardOptions fwd = o.forward;
  fwd.sample_decomposition = fwd.sample_decomposition || o.fit.aero_correction == AeroCorrectionForm::kPerTerm;
  AEROMU_ASSIGN_OR_RETURN(ForwardModel fm, ForwardModel::Create(model, d, fwd));
  s.forward = std::make_shared<const ForwardModel>(std::move(fm));
  s.model_name = model.name;
  s.theory = aero::TheoryName(o.forward.theory ? *o.forward.theory : model.aero.theory);
  s.b_ref = s.forward->fit_nominal_system().b_ref;
  if (!s.forward->has_nominal_system()) return s;  // for candidate fits only
  const aeroelastic::AeroelasticSystem& nominal = s.forward->nominal_system().system;

  // WHERE: the nominal model as the H1 estimate sees it.
  const std::vector<bool> all(d.num_speeds(), true);
  AEROMU_RETURN_IF_ERROR(s.forward->Predict(nominal, {}, all, &s.windowed));
  s.cells = ResidualCells(d, s.windowed, BandEdges(d));
  s.poles = ComparePoles(d, s.windowed, nominal);
  s.signatures = ComputeSignatures(d, s.windowed, nominal.b_ref);
  return s;
}

StatusOr<FitResult> FitNone(const DiagnosisSetup& s, const DiagnosisOptions& o) {
  return FitHypothesis(*s.forward, Hypothesis{}, o.fit);
}

namespace {

// `none` first: every other hypothesis starts from its nuisance (frequency
// factors, aerodynamic correction), so that it cannot end worse than `none`.
FitOptions WarmStart(const DiagnosisOptions& o, const FitResult& none) {
  FitOptions warm = o.fit;
  warm.start_omega_factors = none.omega_factors;
  warm.start_correction = none.aero_correction;
  return warm;
}

}  // namespace

SingleFits FitSingles(const DiagnosisSetup& s, const FitResult& none, const DiagnosisOptions& o, std::size_t begin,
                      std::size_t end) {
  end = std::min(end, o.candidates.size());
  begin = std::min(begin, end);
  const FitOptions warm = WarmStart(o, none);
  const std::vector<Effect> effects(o.candidates.begin() + static_cast<std::ptrdiff_t>(begin),
                                    o.candidates.begin() + static_cast<std::ptrdiff_t>(end));
  std::vector<Hypothesis> singles;
  for (Effect e : effects) singles.push_back(Hypothesis{{e}});
  std::vector<StatusOr<FitResult>> fits(singles.size(), Status(StatusCode::kInternal, "not run"));
  // The costliest first; results stay in candidate order.
  const std::vector<std::size_t> order = CostliestFirst(effects);
  ForEach(o.parallel_for, static_cast<int>(singles.size()),
          [&](int k) { fits[order[k]] = FitHypothesis(*s.forward, singles[order[k]], warm); });
  SingleFits out;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    if (fits[i].ok())
      out.fits.push_back(std::move(*fits[i]));
    else
      out.failed.push_back({singles[i].Name(), fits[i].status().message()});
  }
  return out;
}

StatusOr<DiagnosisResult> ConcludeDiagnosis(const DiagnosisSetup& s, std::vector<FitResult> done,
                                            const DiagnosisOptions& o, std::vector<FailedFit> failed) {
  if (done.empty() || !done[0].hypothesis.effects.empty())
    return InvalidArgument("ConcludeDiagnosis: the fits must start with `none`");
  if (!s.forward->has_nominal_system())
    return FailedPrecondition("ConcludeDiagnosis: the setup is for candidate fits only (forward.nominal_table = false)");
  const aeroelastic::WingModel& model = s.model;
  const ForwardModel& fm = *s.forward;
  DiagnosisResult res;
  res.data = *s.data;
  const DataSet& d = res.data;
  res.model_name = s.model_name;
  res.theory = s.theory;
  res.measured_flutter = o.measured_flutter;
  res.b_ref = s.b_ref;
  res.cells = s.cells;
  res.poles = s.poles;
  res.signatures = s.signatures;
  res.failed_fits = failed;
  const std::vector<std::complex<double>>& windowed = s.windowed;
  const std::vector<bool> all(d.num_speeds(), true);
  const aeroelastic::AeroelasticSystem& nominal = fm.nominal_system().system;
  const FitOptions warm = WarmStart(o, done[0]);
  const int n_all = done[0].n_train + done[0].n_holdout;
  auto score = [&](const FitResult& f) {
    return std::log(std::max((f.chi2_train + f.chi2_holdout) / n_all, o.chi2_floor)) + f.n_params * o.param_penalty +
           Threshold(o, f.hypothesis);
  };
  std::vector<double> speeds = o.flutter_speeds_m_s;
  if (speeds.empty()) {
    // 157 speeds whatever the tunnel's scale (every 0.25 m/s from 3 to 42 m/s for 6-14 m/s data).
    const double u0 = 0.5 * d.speeds_m_s.front(), u1 = 3.0 * d.speeds_m_s.back();
    for (int i = 0; i <= 156; ++i) speeds.push_back(u0 + (u1 - u0) * i / 156.0);
  }
  // A model's flutter point on `speeds`: its table must reach their lowest speed, below the
  // data's (a model with a stiff mounted store keeps a higher wing mode, whose k at half the
  // lowest tunnel speed is past the data's table: the p-k refused it and its flutter point
  // was taken as none in range, 50 of the sealed s2027 cases' store fits).
  auto flutter_of_model = [&](const aeroelastic::WingModel& m) {
    StatusOr<aeroelastic::WingSystem> ws = fm.Build(m, *std::min_element(speeds.begin(), speeds.end()));
    if (ws.ok()) return Flutter(ws->system, speeds);
    FlutterPoint none;
    none.error = "the model's build failed: " + ws.status().message();
    return none;
  };
  // What the nominal model alone decides depends on no fit, so it runs beside the pair
  // fits (on the benchmark's data it was the conclusion's longest serial step): its
  // flutter point (the written model's table then finds the lattice's factors cached,
  // dlm/lattice_cache.h), its alpha_required, and WHERE by mu_val per block group (its
  // points need the nominal FRF at the lines).
  AEROMU_RETURN_IF_ERROR(fm.Predict(nominal, {}, all, &res.model_before, false));
  std::vector<UncertaintyGroup> groups;
  std::vector<robust::MeasuredFrf> group_points;
  if (o.mu_val_points_per_cell > 0) {
    groups = UncertaintyGroups(nominal, NumCirculationTerms(fm.nominal()));
    group_points = LocalisationPoints(d, res.model_before, windowed, o.mu_val_points_per_cell);
  }
  const robust::MuValOptions group_options = LocalisationOptions(
      d.noise_source == "coherence" ? d.averages : 0, static_cast<int>(d.points.size()));
  std::vector<MuValGroup> tested(groups.size());
  std::optional<FlutterPoint> nominal_flutter;
  std::optional<double> alpha_before;
  const int nominal_tasks = 2 + static_cast<int>(groups.size());
  auto nominal_task = [&](int t) {
    switch (t) {
      case 0: nominal_flutter = flutter_of_model(fm.nominal()); break;
      case 1: alpha_before = AlphaRequired(nominal, fm.nominal(), d, o.alpha_points); break;
      default: tested[t - 2] = TestGroup(nominal, groups[t - 2], group_points, group_options);
    }
  };
  // Pairs of the best single with the runners-up that are not its FRF twin and with the
  // score test's partner, started from the singles' values.
  std::map<std::string, PartnerScore> partner_scores;  // the score test's, per partner
  std::string score_test_base;
  // Per fit in `done`: its score's share for the choice of its partner by the residual.
  std::map<int, double> look_elsewhere;
  {
    std::vector<int> order;
    for (int i = 1; i < static_cast<int>(done.size()); ++i) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return score(done[a]) < score(done[b]); });
    std::vector<int> partners;
    for (std::size_t k = 1; k < order.size(); ++k)
      if (!FrfTwins(done[order[0]].hypothesis.effects[0], done[order[k]].hypothesis.effects[0]))
        partners.push_back(order[k]);
    std::vector<std::pair<int, int>> pairs;
    int score_test_pair = -1;  // its index in `pairs`
    std::map<int, double> elsewhere;  // per index in `pairs`: picked by the residual
    auto paired = [&](int partner) {
      for (const auto& [x, y] : pairs)
        if (y == partner) return true;
      return false;
    };
    for (std::size_t k = 0; k < partners.size() && static_cast<int>(pairs.size()) < o.pair_partners; ++k)
      pairs.push_back({order[0], partners[k]});
    // And with the partner the score test at the best single's optimum asks for, when it
    // is not among those: the effect the best single masks ranks low alone (s78/c038: a
    // latency with damping; the damping alone at chi2_eff 325, behind the servo's 23 and
    // the root springs). The runners-up stay, since the test's one step cannot follow
    // the effects that move the modes (s78/c039: a soft root shows no fall at its step).
    if (o.pair_partner_by_score && partners.size() > pairs.size()) {
      const FitResult& a = done[order[0]];
      std::vector<double> predicted(partners.size(), std::numeric_limits<double>::infinity());
      std::vector<std::optional<PartnerScore>> tested(partners.size());
      ForEach(o.parallel_for, static_cast<int>(partners.size()), [&](int i) {
        const FitResult& b = done[partners[i]];
        const StatusOr<PartnerScore> ps = ScorePartner(fm, a, b.hypothesis.effects[0], warm);
        if (!ps.ok()) return;
        tested[i] = *ps;
        if (!(ps->chi2_decrease > 0.0)) return;
        const Hypothesis h{{a.hypothesis.effects[0], b.hypothesis.effects[0]}};
        predicted[i] = std::log(std::max((a.chi2_train - ps->chi2_decrease + a.chi2_holdout) / n_all, o.chi2_floor)) +
                       (a.n_params + b.n_params) * o.param_penalty + Threshold(o, h);
      });
      for (const auto& t : tested)
        if (t) partner_scores[EffectName(t->partner)] = *t;
      score_test_base = EffectName(a.hypothesis.effects[0]);
      const auto best = std::min_element(predicted.begin(), predicted.end());
      const int pick = partners[best - predicted.begin()];
      // A partner picked among N by the residual: a prior of 1/N on it, so that the best of
      // N look-alikes is not taken for evidence (s78: with it the pair's false partners
      // lose, Brier 0.342 -> 0.323, and c038's damping stays).
      const double picked_among_n = std::log(static_cast<double>(partners.size())) / o.sharpness;
      if (std::isfinite(*best) && !paired(pick)) {
        pairs.push_back({order[0], pick});
        score_test_pair = static_cast<int>(pairs.size()) - 1;
        elsewhere[score_test_pair] = picked_among_n;
      }
      // When the best single leaves the data unexplained, a partner the test found no fall
      // for on the model, though its linearisation promised one, may still be there: the
      // single's values have absorbed part of it, and a step from its null cannot reach it
      // (s78s/c010, an 18 ms latency with a store at 3.2 Hz: the store's single sat at
      // 15.8 Hz, the test's step fell by 0, linearised 1.3e3; c020, a latency with a
      // blockage: 0 on the model, 2.95e3 linearised). So the most promising of those, by
      // that promise, are fitted as pairs with the partner's own start scan.
      const double chi2_a = (a.chi2_train + a.chi2_holdout) / n_all;
      if (o.unexplained_pairs > 0 && chi2_a > o.unexplained_chi2) {
        std::vector<int> promising;
        for (std::size_t i = 0; i < partners.size(); ++i)
          if (tested[i] && !(tested[i]->chi2_decrease > 0.0) && tested[i]->linear_prediction > 0.0)
            promising.push_back(static_cast<int>(i));
        std::stable_sort(promising.begin(), promising.end(),
                         [&](int x, int y) { return tested[x]->linear_prediction > tested[y]->linear_prediction; });
        int added = 0;
        for (int i : promising) {
          if (added == o.unexplained_pairs) break;
          if (paired(partners[i])) continue;
          pairs.push_back({order[0], partners[i]});
          elsewhere[static_cast<int>(pairs.size()) - 1] = picked_among_n;
          ++added;
        }
      }
    }
    std::vector<StatusOr<FitResult>> pf(pairs.size(), Status(StatusCode::kInternal, "not run"));
    ForEach(o.parallel_for, static_cast<int>(pairs.size()) + nominal_tasks, [&](int i) {
      if (i >= static_cast<int>(pairs.size())) return nominal_task(i - static_cast<int>(pairs.size()));
      const FitResult& a = done[pairs[i].first];
      const FitResult& b = done[pairs[i].second];
      // From the better single's nuisance: with the partner at its null that start is
      // the single's own optimum, so the pair never starts worse (FitHypothesis).
      FitOptions fo = warm;
      fo.start_omega_factors = a.omega_factors;
      fo.start_correction = a.aero_correction;
      fo.start = {a.values[0], b.values[0]};
      // The pairs for an unexplained best single: picked by the residual, not by the test's step.
      if (i != score_test_pair && elsewhere.count(i)) {
        // The partner scanned from its null on the nominal nuisance (factors 1, no
        // correction), since the single's correction has absorbed part of the partner
        // (on the benchmark's data the store's pair ended at chi2_eff 4.6 scanned from
        // it, 2.3 from the nominal); and tried from both singles' values. Such a pair may
        // end worse than its single, which then outranks it.
        fo.extra_starts.push_back({fo.start, a.omega_factors, a.aero_correction});
        fo.start = {a.values[0], SpecFor(b.hypothesis.effects[0], model).NullValues()};
        fo.scan_effect = 1;
        fo.start_omega_factors = Eigen::VectorXd();
        fo.start_correction = AeroCorrection{};
      }
      // The score test's pair also from its step, which a local fit from these need not
      // reach (a servo at its 400 Hz null has no slope in its frequency). Not the
      // runner-up's: from a lower start its fit can end in a worse minimum (s78/c033, a
      // flap loss with damping, lost its damping so; c028 and c034, plates, their mass).
      if (i == score_test_pair) {
        const PartnerScore& t = partner_scores.at(EffectName(b.hypothesis.effects[0]));
        fo.extra_starts.push_back({t.values, t.omega_factors, t.aero_correction});
      }
      pf[i] = FitHypothesis(fm, Hypothesis{{a.hypothesis.effects[0], b.hypothesis.effects[0]}}, fo);
    });
    for (std::size_t i = 0; i < pf.size(); ++i) {
      if (pf[i].ok()) {
        if (const auto it = elsewhere.find(static_cast<int>(i)); it != elsewhere.end())
          look_elsewhere[static_cast<int>(done.size())] = it->second;
        done.push_back(std::move(*pf[i]));
      } else {
        const Hypothesis h{{done[pairs[i].first].hypothesis.effects[0], done[pairs[i].second].hypothesis.effects[0]}};
        res.failed_fits.push_back({h.Name(), pf[i].status().message()});
      }
    }
  }
  // A single contains each of its pairs with the partner at its null. Where the pair's
  // point, the partner removed, is below the single's optimum, the pair's fit found a
  // better basin of the single's own effect (s77/c016 of the virtual tunnel: a store
  // with a 0.1 ms latency, the latency at its bound, ranked above the store alone): the
  // single is fitted again from there, so that no pair is named for its single's basin.
  if (o.singles_from_pairs) {
    std::map<std::size_t, std::size_t> single_of;  // effect -> its single in `done`
    for (std::size_t i = 1; i < done.size(); ++i)
      if (done[i].hypothesis.effects.size() == 1) single_of[static_cast<std::size_t>(done[i].hypothesis.effects[0])] = i;
    struct Trial {
      std::size_t single, pair, member;
      double objective = std::numeric_limits<double>::infinity();
    };
    std::vector<Trial> trials;
    for (std::size_t p = 1; p < done.size(); ++p)
      if (done[p].hypothesis.effects.size() == 2)
        for (std::size_t m = 0; m < 2; ++m)
          if (const auto it = single_of.find(static_cast<std::size_t>(done[p].hypothesis.effects[m]));
              it != single_of.end() && Objective(done[p]) < Objective(done[it->second]))
            trials.push_back({it->second, p, m});
    // The pair's nuisance; a store's extra mode (the highest at its null) dropped.
    auto start_of = [&](const Trial& t) {
      const FitResult& single = done[t.single];
      const FitResult& pair = done[t.pair];
      FitOptions fo = warm;
      fo.start = {pair.values[t.member]};
      fo.start_omega_factors = pair.omega_factors.head(std::min(pair.omega_factors.size(), single.omega_factors.size()));
      fo.start_correction = pair.aero_correction;
      const Eigen::Index rows = std::min(pair.aero_correction.c.rows(), single.aero_correction.c.rows());
      fo.start_correction.c = pair.aero_correction.c.topRows(rows);
      fo.cold_start = false;
      return fo;
    };
    ForEach(o.parallel_for, static_cast<int>(trials.size()), [&](int i) {
      Trial& t = trials[i];
      const FitOptions fo = start_of(t);
      t.objective = ObjectiveAt(fm, done[t.single].hypothesis, fo, fo.start, fo.start_omega_factors, fo.start_correction);
    });
    std::map<std::size_t, const Trial*> best;  // per single, its best pair's point below it
    for (const Trial& t : trials)
      if (t.objective < Objective(done[t.single]) && (!best.count(t.single) || t.objective < best[t.single]->objective))
        best[t.single] = &t;
    std::vector<const Trial*> refit;
    for (const auto& [single, t] : best) refit.push_back(t);
    std::vector<StatusOr<FitResult>> rf(refit.size(), Status(StatusCode::kInternal, "not run"));
    ForEach(o.parallel_for, static_cast<int>(refit.size()),
            [&](int i) { rf[i] = FitHypothesis(fm, done[refit[i]->single].hypothesis, start_of(*refit[i])); });
    for (std::size_t i = 0; i < refit.size(); ++i)
      if (rf[i].ok() && Objective(*rf[i]) < Objective(done[refit[i]->single])) done[refit[i]->single] = std::move(*rf[i]);
  }
  // A measured flutter point scores every hypothesis's written model on its flutter speed
  // (a Gaussian in ln V, in the units of s: kappa s is a log-likelihood).
  // The written models' flutter points are kept for "before" and "after" below.
  std::vector<double> flutter_term(done.size(), 0.0), flutter_speed(done.size(), 0.0);
  std::vector<std::optional<FlutterPoint>> flutter_of(done.size());
  flutter_of[0] = nominal_flutter;  // found beside the pair fits
  if (o.measured_flutter && o.flutter_speed_sigma > 0.0) {
    ForEach(o.parallel_for, static_cast<int>(done.size()), [&](int i) {
      flutter_speed[i] = std::nan("");
      if (i > 0) {
        StatusOr<aeroelastic::WingModel> m = fm.ModelWith(done[i].hypothesis, done[i].values);
        if (!m.ok()) {
          flutter_of[i] = FlutterPoint{};
          flutter_of[i]->error = "its model could not be written: " + m.status().message();
          return;
        }
        flutter_of[i] = flutter_of_model(*m);
      }
      if (flutter_of[i]->found) flutter_speed[i] = flutter_of[i]->speed_m_s;
    });
    const double v_m = o.measured_flutter->speed_m_s, sig = o.flutter_speed_sigma;
    for (std::size_t i = 0; i < done.size(); ++i) {
      // None in range: at least past its end.
      const double v = std::isfinite(flutter_speed[i]) ? flutter_speed[i] : std::max(speeds.back(), v_m);
      const double l = std::log(v / v_m);
      flutter_term[i] = l * l / (2.0 * sig * sig) / o.sharpness;
    }
  }
  std::vector<double> S(done.size());
  for (std::size_t i = 0; i < done.size(); ++i)
    S[i] = score(done[i]) + LookElsewhere(look_elsewhere, static_cast<int>(i)) + flutter_term[i];
  std::vector<int> rank(done.size());
  for (std::size_t i = 0; i < rank.size(); ++i) rank[i] = static_cast<int>(i);
  std::sort(rank.begin(), rank.end(), [&](int a, int b) { return S[a] < S[b]; });
  const FitResult& best = done[rank[0]];
  const double s_min = S[rank[0]];
  const double chi2_best = (best.chi2_train + best.chi2_holdout) / n_all;
  const double chi2_none = (done[0].chi2_train + done[0].chi2_holdout) / n_all;
  const bool unexplained = chi2_best > o.unexplained_chi2 && chi2_best > o.unexplained_share * chi2_none;
  const double s_unexplained = s_min + (unexplained ? -0.1 : 0.5);
  std::vector<double> w(done.size());
  double wsum = std::exp(-o.sharpness * (s_unexplained - s_min));
  for (std::size_t i = 0; i < done.size(); ++i) wsum += w[i] = std::exp(-o.sharpness * (S[i] - s_min));
  for (double& x : w) x /= wsum;
  const double w_unexplained = std::exp(-o.sharpness * (s_unexplained - s_min)) / wsum;

  // Candidates: one entry per effect; a pair's weight is shared by its two effects.
  std::map<std::string, double> prob;
  prob["unexplained"] = w_unexplained;
  for (std::size_t i = 0; i < done.size(); ++i) {
    const auto& ef = done[i].hypothesis.effects;
    if (ef.empty()) prob["none"] += w[i];
    for (Effect e : ef) prob[EffectName(e)] += w[i] / static_cast<double>(ef.size());
  }
  const std::vector<bool> held = d.held_out;
  auto held_mean = [&](const FitResult& f) {
    double c = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < d.points.size(); ++i)
      if (held[d.points[i].speed]) {
        c += std::norm(d.points[i].g - f.prediction[i]) / (d.points[i].sigma * d.points[i].sigma);
        ++n;
      }
    return n ? c / n : 0.0;
  };
  // Out of the library, the best fix may still carry part of the gap: written when it
  // predicts the held-out speeds (no fit saw them) markedly better than `none` and the
  // measured flutter point no worse. On the FRFs alone nothing checks which way a partial
  // fix moves the flutter speed (a damping fix of a store raises it; the sealed suite's
  // two large stores lowered it by 17 and 26 %), so without a flutter point none is written.
  const bool any_held = std::find(held.begin(), held.end(), true) != held.end();
  const bool flutter_checked = o.measured_flutter && o.flutter_speed_sigma > 0.0;
  const double held_none = held_mean(done[0]), held_best = held_mean(best);
  const bool partial_fix = unexplained && flutter_checked && !best.hypothesis.effects.empty() && any_held &&
                           held_none > 1.0 && held_none - held_best >= o.partial_fix_share * (held_none - 1.0) &&
                           flutter_term[rank[0]] <= flutter_term[0];
  for (std::size_t i = 0; i < done.size(); ++i) {
    if (done[i].hypothesis.effects.size() > 1) continue;
    const FitResult& f = done[i];
    CandidateResult c;
    c.effect = f.hypothesis.Name();
    c.probability = prob[c.effect];
    c.score = S[i];
    c.converged = f.converged;
    c.held_out_chi2 = held_mean(f);
    c.fit_chi2_eff = f.chi2_train / std::max(1, f.n_train);
    if (!f.hypothesis.effects.empty()) {
      const EffectSpec spec = SpecFor(f.hypothesis.effects[0], model);
      for (std::size_t k = 0; k < spec.params.size(); ++k) {
        c.param_names.push_back(spec.params[k].name);
        c.values.push_back(f.values[0][k]);
        if (!f.intervals.empty()) c.intervals.push_back(f.intervals[0][k]);
      }
      c.evidence.push_back("signature: " + spec.signature);
    }
    c.evidence.push_back("chi2_eff per point " + Fmt((f.chi2_train + f.chi2_holdout) / n_all) + " (none " +
                         Fmt(chi2_none) + "), score " + Fmt(S[i] - s_min, 3) + " above the best");
    c.evidence.push_back("held-out chi2 of the fit " + Fmt(c.held_out_chi2) + " (none " + Fmt(held_none) + ")");
    if (flutter_of[i] && !flutter_of[i]->error.empty())
      c.evidence.push_back("its written model has no flutter point: " + flutter_of[i]->error +
                           " (scored as none in range)");
    else if (o.measured_flutter && o.flutter_speed_sigma > 0.0)
      c.evidence.push_back("its written model flutters at " +
                           (std::isfinite(flutter_speed[i]) ? Fmt(flutter_speed[i]) + " m/s" : std::string("no speed in range")) +
                           " against the measured " + Fmt(o.measured_flutter->speed_m_s) + " m/s (score +" +
                           Fmt(flutter_term[i], 3) + ")");
    if (const auto it = partner_scores.find(c.effect); it != partner_scores.end())
      c.evidence.push_back("score test as the partner of " + score_test_base + ": training chi2 falls by " +
                           Fmt(it->second.chi2_decrease) + " at the pair's first step (linearised " +
                           Fmt(it->second.linear_prediction) + ")");
    const Signatures& g = res.signatures;
    const Effect* e = f.hypothesis.effects.empty() ? nullptr : &f.hypothesis.effects[0];
    if (e && (*e == Effect::kActuator || *e == Effect::kSensorDelay || *e == Effect::kFlapEffectiveness))
      c.evidence.push_back("a common output factor explains " + Fmt(100 * g.common_output_factor, 2) +
                           " % of the required correction");
    if (e && *e == Effect::kSensorDelay)
      c.evidence.push_back("phase of the common factor ~ -omega tau with tau = " + Fmt(g.phase_linear_in_f_s * 1e3) + " ms");
    if (e)
      c.evidence.push_back("correction collapses in k: " + Fmt(100 * g.k_collapse, 2) + " %, in omega: " +
                           Fmt(100 * g.omega_collapse, 2) + " %");
    res.candidates.push_back(std::move(c));
  }
  {
    CandidateResult u;
    u.effect = "unexplained";
    u.probability = w_unexplained;
    u.score = s_unexplained;
    u.held_out_chi2 = u.fit_chi2_eff = std::nan("");  // no model to score
    u.evidence.push_back("best fix (" + best.hypothesis.Name() + ") leaves chi2_eff per point " + Fmt(chi2_best) +
                         " of the nominal " + Fmt(chi2_none));
    if (unexplained && !best.hypothesis.effects.empty() && any_held)
      u.evidence.push_back("its held-out chi2 " + Fmt(held_best) + " against none's " + Fmt(held_none) + ": " +
                           (partial_fix        ? "written as a partial fix"
                            : !flutter_checked ? "not written (a partial fix needs a measured flutter point)"
                            : flutter_term[rank[0]] > flutter_term[0]
                                ? "not written (its flutter speed is further from the measured one than none's)"
                                : "not written (less than the share asked of a partial fix)"));
    res.candidates.push_back(std::move(u));
  }
  for (const FailedFit& f : failed) {
    CandidateResult c;
    c.effect = f.hypothesis;
    c.score = c.held_out_chi2 = c.fit_chi2_eff = std::nan("");
    c.evidence.push_back("the fit failed: " + f.error);
    res.candidates.push_back(std::move(c));
  }
  std::stable_sort(res.candidates.begin(), res.candidates.end(),
                   [](const CandidateResult& a, const CandidateResult& b) { return a.probability > b.probability; });
  for (int i : rank)
    res.hypotheses.push_back({done[i].hypothesis.Name(), S[i], w[i], (done[i].chi2_train + done[i].chi2_holdout) / n_all,
                              held_mean(done[i]), done[i].n_params, LookElsewhere(look_elsewhere, i),
                              flutter_term[i], flutter_speed[i]});

  // The selected explanation and what it resembles.
  aeroelastic::WingModel updated = fm.nominal();  // the model in the diagnosis's theory
  if (unexplained) {
    res.effects = {"unexplained"};
    if (partial_fix) {
      for (Effect e : best.hypothesis.effects) res.written_effects.push_back(EffectName(e));
      AEROMU_ASSIGN_OR_RETURN(updated, fm.ModelWith(best.hypothesis, best.values));
    }
  } else if (best.hypothesis.effects.empty()) {
    res.effects = {"none"};
  } else {
    for (Effect e : best.hypothesis.effects) res.effects.push_back(EffectName(e));
    res.written_effects = res.effects;
    AEROMU_ASSIGN_OR_RETURN(updated, fm.ModelWith(best.hypothesis, best.values));
    const double w_best = w[rank[0]];
    for (std::size_t k = 1; k < rank.size(); ++k) {
      const auto& ef = done[rank[k]].hypothesis.effects;
      if (ef.size() != 1 || w[rank[k]] < w_best / 3.0) continue;
      const std::string n = EffectName(ef[0]);
      if (std::find(res.effects.begin(), res.effects.end(), n) == res.effects.end() &&
          std::find(res.confounded_with.begin(), res.confounded_with.end(), n) == res.confounded_with.end())
        res.confounded_with.push_back(n);
    }
  }
  res.updated_model = updated;
  if (!res.written_effects.empty())
    for (std::size_t e = 0; e < best.hypothesis.effects.size(); ++e) {
      const EffectSpec spec = SpecFor(best.hypothesis.effects[e], model);
      WrittenEffect w{EffectName(best.hypothesis.effects[e]), {}, best.values[e], {}};
      for (const ParamSpec& p : spec.params) w.param_names.push_back(p.name);
      if (e < best.intervals.size()) w.intervals = best.intervals[e];
      res.written_parameters.push_back(std::move(w));
    }

  // HOW FAR: the written model exactly (rebuilt), its FRF at the lines.
  AEROMU_ASSIGN_OR_RETURN(const aeroelastic::WingSystem after, fm.Build(updated));
  const std::size_t written = unexplained && !partial_fix ? 0 : static_cast<std::size_t>(rank[0]);  // `updated`'s
  AEROMU_RETURN_IF_ERROR(fm.Predict(after.system, {}, all, &res.model_after, false));
  res.fit_before = done[0].prediction;
  res.fit_after = done[written].prediction;
  const HeldOutMetrics mb = Metrics(d, res.model_before), ma = Metrics(d, res.model_after);
  res.held_out_chi2 = {mb.chi2, ma.chi2};
  res.magnitude_db_rms = {mb.db_rms, ma.db_rms};
  res.phase_deg_rms = {mb.deg_rms, ma.deg_rms};
  res.one_minus_frac = {mb.one_minus_frac, ma.one_minus_frac};
  std::vector<std::complex<double>> wa;
  AEROMU_RETURN_IF_ERROR(fm.Predict(after.system, {}, all, &wa));
  res.held_out_chi2_windowed = {Metrics(d, windowed).chi2, Metrics(d, wa).chi2};
  // The written model's two figures, on the fits' workers (the nominal's ran beside the pairs).
  res.flutter_before = *flutter_of[0];
  std::optional<double> alpha_after;
  ForEach(o.parallel_for, 2, [&](int i) {
    if (i == 0)
      res.flutter_after = flutter_of[written] ? *flutter_of[written] : flutter_of_model(updated);
    else
      alpha_after = AlphaRequired(after.system, updated, d, o.alpha_points);
  });
  if (alpha_before && alpha_after) res.alpha_required = BeforeAfter{*alpha_before, *alpha_after};
  res.mu_val_groups.points = static_cast<int>(group_points.size());
  res.mu_val_groups.groups = std::move(tested);
  return res;
}

StatusOr<DiagnosisResult> Diagnose(const aeroelastic::WingModel& model, const std::vector<io::MeasuredFrfRow>& rows,
                                   const DiagnosisOptions& o, const std::string& source) {
  AEROMU_ASSIGN_OR_RETURN(const DiagnosisSetup setup, SetUpDiagnosis(model, rows, o, source));
  std::vector<FitResult> fits;
  {
    AEROMU_ASSIGN_OR_RETURN(FitResult none, FitNone(setup, o));
    fits.push_back(std::move(none));
  }
  SingleFits singles = FitSingles(setup, fits[0], o, 0, o.candidates.size());
  fits.insert(fits.end(), std::make_move_iterator(singles.fits.begin()), std::make_move_iterator(singles.fits.end()));
  return ConcludeDiagnosis(setup, std::move(fits), o, std::move(singles.failed));
}

}  // namespace aeromu::diagnosis
