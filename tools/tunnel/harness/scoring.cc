#include "tools/tunnel/harness/scoring.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

namespace aeromu::tunnel {

const std::vector<std::string>& DiagnosisClasses() {
  static const std::vector<std::string> kClasses = {
      "none", "end_plates", "flap_effectiveness", "actuator", "sensor_delay", "structural_damping",
      "added_mass", "root_flexibility", "wall_blockage", "mounted_store", "unexplained"};
  return kClasses;
}

Status ReadDiagnosis(const nlohmann::json& j, CaseRecord* r) {
  if (!j.is_object()) return InvalidArgument("diagnosis: not a JSON object");
  if (!j.contains("candidates") || !j["candidates"].is_array())
    return InvalidArgument("diagnosis: \"candidates\" missing or not a list");
  if (!j.contains("diagnosis") || !j["diagnosis"].contains("effects") || !j["diagnosis"]["effects"].is_array())
    return InvalidArgument("diagnosis: \"diagnosis.effects\" missing or not a list");
  r->ranking.clear();
  r->probability.clear();
  r->diagnosis.clear();
  for (const auto& e : j["diagnosis"]["effects"]) {
    if (!e.is_string()) return InvalidArgument("diagnosis: diagnosis.effects holds a non-string");
    r->diagnosis.push_back(e.get<std::string>());
  }
  if (r->diagnosis.empty()) return InvalidArgument("diagnosis: diagnosis.effects is empty");
  double total = 0.0;
  std::vector<std::string> cand;
  for (size_t i = 0; i < j["candidates"].size(); ++i) {
    const auto& c = j["candidates"][i];
    if (!c.contains("effect") || !c["effect"].is_string() || !c.contains("probability") ||
        !c["probability"].is_number())
      return InvalidArgument("diagnosis: candidates[" + std::to_string(i) + "] needs \"effect\" and \"probability\"");
    const double p = c["probability"].get<double>();
    if (!(p >= 0.0 && p <= 1.0 + 1e-9))
      return InvalidArgument("diagnosis: candidates[" + std::to_string(i) + "].probability outside [0, 1]");
    const std::string e = c["effect"].get<std::string>();
    r->probability[e] += p;
    total += p;
    cand.push_back(e);
  }
  if (total > 0.0 && std::abs(total - 1.0) > 1e-3)
    for (auto& [e, p] : r->probability) p /= total;  // the contract says they sum to 1
  for (const std::string& e : r->diagnosis)
    if (std::find(r->ranking.begin(), r->ranking.end(), e) == r->ranking.end()) r->ranking.push_back(e);
  for (const std::string& e : cand)
    if (std::find(r->ranking.begin(), r->ranking.end(), e) == r->ranking.end()) r->ranking.push_back(e);
  const nlohmann::json* hc = nullptr;
  if (j.contains("shrinkage") && j["shrinkage"].contains("held_out_chi2")) hc = &j["shrinkage"]["held_out_chi2"];
  if (hc && hc->contains("before") && (*hc)["before"].is_number()) r->g_before_reported = (*hc)["before"].get<double>();
  if (hc && hc->contains("after") && (*hc)["after"].is_number()) r->g_after_reported = (*hc)["after"].get<double>();
  return Status::Ok();
}

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string Class(const std::string& e) {
  const auto& c = DiagnosisClasses();
  return std::find(c.begin(), c.end(), e) != c.end() ? e : "other";
}

bool InTop(const CaseRecord& r, const std::string& label, size_t k) {
  for (size_t i = 0; i < std::min(k, r.ranking.size()); ++i)
    if (r.ranking[i] == label) return true;
  return false;
}

}  // namespace

SuiteScore Score(const std::vector<CaseRecord>& records) {
  SuiteScore s;
  s.cases = static_cast<int>(records.size());
  for (int b = 0; b < 5; ++b) s.reliability.push_back({0.2 * b, 0.2 * (b + 1)});
  std::vector<double> none_g;
  for (const CaseRecord& r : records)
    if (r.labels == std::vector<std::string>{"none"} && r.g_before) none_g.push_back(*r.g_before);
  if (!none_g.empty()) {
    s.g_floor = Median(none_g);
    s.g_floor_source = "median G_before of " + std::to_string(none_g.size()) + " none case(s)";
  } else {
    s.g_floor_source = "1 (no none case)";
  }
  int top1 = 0, top3 = 0;
  double brier = 0.0, any1 = 0.0, both3 = 0.0, jac = 0.0;
  std::vector<double> sv, fe_before, fe_after;
  for (const CaseRecord& r : records) {
    if (!r.ok) ++s.failures;
    const bool single = r.labels.size() == 1;
    if (single) {
      ++s.single;
      const std::string t = r.labels[0];
      const std::string pred = r.ok && !r.ranking.empty() ? Class(r.ranking[0]) : "(failed)";
      s.confusion[t][pred] += 1;
      const bool hit1 = r.ok && !r.ranking.empty() && r.ranking[0] == t;
      top1 += hit1;
      top3 += r.ok && InTop(r, t, 3);
      double b = 0.0;
      std::set<std::string> seen;
      for (const auto& [e, p] : r.probability) {
        b += std::pow(p - (e == t ? 1.0 : 0.0), 2);
        seen.insert(e);
      }
      if (!seen.count(t)) b += 1.0;  // the truth got probability 0
      brier += r.ok ? b : 2.0;
      if (r.ok && !r.ranking.empty()) {
        const auto it = r.probability.find(r.ranking[0]);
        const double p = it == r.probability.end() ? 0.0 : it->second;
        const int bin = std::min(4, static_cast<int>(p / 0.2));
        ReliabilityBin& rb = s.reliability[bin];
        rb.mean_probability += p;
        rb.accuracy += hit1;
        ++rb.count;
      }
    } else {
      ++s.pairs;
      if (r.ok) {
        any1 += !r.ranking.empty() && std::count(r.labels.begin(), r.labels.end(), r.ranking[0]);
        bool all = true;
        for (const std::string& l : r.labels) all = all && InTop(r, l, 3);
        both3 += all;
        std::set<std::string> a(r.labels.begin(), r.labels.end()), d(r.diagnosis.begin(), r.diagnosis.end());
        int inter = 0;
        for (const std::string& x : a) inter += d.count(x);
        jac += static_cast<double>(inter) / (a.size() + d.size() - inter);
      }
    }
    if (r.ok && r.g_before && r.g_after && *r.g_before - s.g_floor >= 2.0 * s.g_floor) {
      const double S = (*r.g_before - *r.g_after) / (*r.g_before - s.g_floor);
      s.shrinkage.push_back({r.id, S});
      sv.push_back(S);
    }
    if (r.flutter_truth && r.flutter_before) fe_before.push_back(std::abs(*r.flutter_before / *r.flutter_truth - 1.0));
    if (r.flutter_truth && r.flutter_after) fe_after.push_back(std::abs(*r.flutter_after / *r.flutter_truth - 1.0));
    if (r.flutter_truth && r.flutter_truth_without_effects &&
        std::abs(*r.flutter_truth / *r.flutter_truth_without_effects - 1.0) > 0.02 && r.flutter_before) {
      ++s.flutter_moved;
      if (r.ok && r.flutter_after &&
          std::abs(*r.flutter_after - *r.flutter_truth) < std::abs(*r.flutter_before - *r.flutter_truth))
        ++s.flutter_improved;
    }
  }
  for (ReliabilityBin& b : s.reliability)
    if (b.count) b.mean_probability /= b.count, b.accuracy /= b.count;
  if (s.single) s.top1 = static_cast<double>(top1) / s.single, s.top3 = static_cast<double>(top3) / s.single,
                s.brier = brier / s.single;
  if (s.pairs) s.pair_any_top1 = any1 / s.pairs, s.pair_both_top3 = both3 / s.pairs, s.pair_jaccard = jac / s.pairs;
  if (!sv.empty()) {
    s.median_shrinkage = Median(sv);
    s.shrinkage_ge_70 = static_cast<double>(std::count_if(sv.begin(), sv.end(), [](double x) { return x >= 0.7; })) / sv.size();
  }
  s.median_flutter_error_before = Median(fe_before);
  s.median_flutter_error_after = Median(fe_after);
  return s;
}

namespace {

std::string Opt(const std::optional<double>& v, int prec = 3) {
  if (!v) return "-";
  std::ostringstream os;
  os << std::setprecision(prec) << *v;
  return os.str();
}

std::string Join(const std::vector<std::string>& v, const char* sep = "+") {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) s += sep;
    s += v[i];
  }
  return s;
}

std::string Pct(double x) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << 100.0 * x << " %";
  return os.str();
}

}  // namespace

std::string FormatReport(const SuiteScore& s, const std::vector<CaseRecord>& records) {
  std::ostringstream os;
  os << std::setprecision(3);
  os << "## Blind diagnosis scores\n\n";
  os << "| cases | single-effect | pairs | failed runs |\n|---|---|---|---|\n";
  os << "| " << s.cases << " | " << s.single << " | " << s.pairs << " | " << s.failures << " |\n\n";
  os << "| metric | value |\n|---|---|\n";
  os << "| top-1 (single) | " << Pct(s.top1) << " |\n| top-3 (single) | " << Pct(s.top3) << " |\n";
  os << "| Brier (single, 0 best, 2 worst) | " << s.brier << " |\n";
  if (s.pairs)
    os << "| pairs: top-1 is one of the two | " << Pct(s.pair_any_top1) << " |\n| pairs: both in top-3 | "
       << Pct(s.pair_both_top3) << " |\n| pairs: Jaccard of diagnosis.effects | " << s.pair_jaccard << " |\n";
  os << "| G floor | " << s.g_floor << " (" << s.g_floor_source << ") |\n";
  os << "| large-gap cases (G_before - floor >= 2 floor) | " << s.shrinkage.size() << " |\n";
  os << "| median S* on the held-out speed | " << s.median_shrinkage << " |\n";
  os << "| large-gap cases with S* >= 0.7 | " << Pct(s.shrinkage_ge_70) << " |\n";
  os << "| effect moves the flutter speed > 2 % | " << s.flutter_moved << " cases, written model closer in "
     << s.flutter_improved << " |\n";
  os << "| median flutter-speed error before / after | " << Pct(s.median_flutter_error_before) << " / "
     << Pct(s.median_flutter_error_after) << " |\n\n";

  std::vector<std::string> cols = DiagnosisClasses();
  cols.push_back("other");
  cols.push_back("(failed)");
  os << "### Confusion matrix (rows: truth, columns: top-1)\n\n| truth \\ top-1 |";
  for (const std::string& c : cols) os << " " << c << " |";
  os << " recall |\n|---|";
  for (size_t i = 0; i <= cols.size(); ++i) os << "---|";
  os << "\n";
  for (const auto& [t, row] : s.confusion) {
    int n = 0;
    for (const auto& [p, k] : row) n += k;
    os << "| " << t << " |";
    for (const std::string& c : cols) {
      const auto it = row.find(c);
      os << " " << (it == row.end() ? 0 : it->second) << " |";
    }
    const auto hit = row.find(t);
    os << " " << Pct(n ? (hit == row.end() ? 0.0 : static_cast<double>(hit->second) / n) : 0.0) << " |\n";
  }
  os << "\n### Reliability of the top-1 probability\n\n| bin | cases | mean p | accuracy |\n|---|---|---|---|\n";
  for (const ReliabilityBin& b : s.reliability)
    os << "| " << b.lo << "-" << b.hi << " | " << b.count << " | " << b.mean_probability << " | " << b.accuracy << " |\n";
  os << "\n### Cases\n\n| case | truth | tier | d | top-1 (p) | top-3 | G before | G after | S* | V_f truth | before | after |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::map<std::string, double> S;
  for (const auto& [id, v] : s.shrinkage) S[id] = v;
  for (const CaseRecord& r : records) {
    std::vector<std::string> top3(r.ranking.begin(), r.ranking.begin() + std::min<size_t>(3, r.ranking.size()));
    std::string top1 = r.ok ? (r.ranking.empty() ? "-" : r.ranking[0]) : "FAILED: " + r.failure;
    if (r.ok && !r.ranking.empty() && r.probability.count(r.ranking[0]))
      top1 += " (" + Opt(r.probability.at(r.ranking[0]), 2) + ")";
    os << "| " << r.id << " | " << Join(r.labels) << " | " << r.tier << " | " << Opt(r.detectability, 3) << " | "
       << top1 << " | " << Join(top3, ", ") << " | " << Opt(r.g_before) << " | " << Opt(r.g_after) << " | "
       << (S.count(r.id) ? Opt(S[r.id]) : "-") << " | " << Opt(r.flutter_truth, 4) << " | "
       << Opt(r.flutter_before, 4) << " | " << Opt(r.flutter_after, 4) << " |\n";
  }
  return os.str();
}

nlohmann::json ScoreJson(const SuiteScore& s, const std::vector<CaseRecord>& records) {
  nlohmann::json j;
  j["cases"] = s.cases;
  j["failures"] = s.failures;
  j["single"] = s.single;
  j["pairs"] = s.pairs;
  j["top1"] = s.top1;
  j["top3"] = s.top3;
  j["brier"] = s.brier;
  j["confusion"] = s.confusion;
  j["reliability"] = nlohmann::json::array();
  for (const ReliabilityBin& b : s.reliability)
    j["reliability"].push_back({{"lo", b.lo}, {"hi", b.hi}, {"count", b.count}, {"mean_probability", b.mean_probability},
                                {"accuracy", b.accuracy}});
  j["pairs_any_top1"] = s.pair_any_top1;
  j["pairs_both_top3"] = s.pair_both_top3;
  j["pairs_jaccard"] = s.pair_jaccard;
  j["g_floor"] = s.g_floor;
  j["g_floor_source"] = s.g_floor_source;
  j["median_shrinkage"] = s.median_shrinkage;
  j["shrinkage_ge_70"] = s.shrinkage_ge_70;
  j["flutter_moved"] = s.flutter_moved;
  j["flutter_improved"] = s.flutter_improved;
  j["median_flutter_error_before"] = s.median_flutter_error_before;
  j["median_flutter_error_after"] = s.median_flutter_error_after;
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  j["records"] = nlohmann::json::array();
  for (const CaseRecord& r : records)
    j["records"].push_back({{"case", r.id}, {"labels", r.labels}, {"tier", r.tier}, {"detectability", r.detectability},
                            {"ok", r.ok}, {"failure", r.failure}, {"ranking", r.ranking}, {"probability", r.probability},
                            {"diagnosis", r.diagnosis}, {"g_before", opt(r.g_before)}, {"g_after", opt(r.g_after)},
                            {"g_before_reported", opt(r.g_before_reported)}, {"g_after_reported", opt(r.g_after_reported)},
                            {"flutter_truth", opt(r.flutter_truth)},
                            {"flutter_truth_without_effects", opt(r.flutter_truth_without_effects)},
                            {"flutter_before", opt(r.flutter_before)}, {"flutter_after", opt(r.flutter_after)}});
  return j;
}

}  // namespace aeromu::tunnel
