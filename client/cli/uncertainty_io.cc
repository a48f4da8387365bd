#include "client/cli/uncertainty_io.h"

#include "core/io/model_file.h"
#include "core/io/uncertainty_file.h"

namespace aeromu::cli {

Status ReadUncertaintyInto(const std::string& path, jobs::JobRequest* r) {
  AEROMU_ASSIGN_OR_RETURN(const std::string text, io::ReadTextFile(path, io::kMaxModelFileBytes));
  AEROMU_ASSIGN_OR_RETURN(const aeroelastic::WingModel model, io::ParseModel(r->model_toml, r->model_source));
  // The job layer's counts (jobs/robust_jobs.cc): the end plate adds a constant tip term.
  const int M = model.structure.KeptModes(), N = model.aero.terms + (model.aero.end_plate_height_m > 0.0 ? 1 : 0);
  StatusOr<io::UncertaintyFile> parsed = io::ParseUncertaintyFile(text, M, N, path);
  if (!parsed.ok()) return Status(parsed.status().code(), "--uncertainty: " + parsed.status().message());
  const io::UncertaintyFile& f = *parsed;
  jobs::UncertaintySpec& u = r->uncertainty;
  u.set = jobs::CoefficientSet::kListed;
  u.coefficients.clear();
  for (const robust::UncertainCoefficient& c : f.uncertainty.coefficients)
    u.coefficients.push_back({c.m == M ? jobs::CoefficientRange::kFlap : c.m + 1, c.n + 1, c.n + 1, c.weight});
  u.structure = f.uncertainty.structure;
  u.alpha = f.uncertainty.alpha;
  u.alpha_table = f.uncertainty.alpha_table;
  u.validated_model_hash = f.model_hash;
  const auto theory = f.validation.find("theory");
  if (theory != f.validation.end()) {
    const std::string* name = std::get_if<std::string>(&theory->second);
    if (name == nullptr) return InvalidArgument("--uncertainty " + path + ": validation.theory: must be a string");
    StatusOr<aero::Theory> t = aero::ParseTheory(*name);
    if (!t.ok()) return InvalidArgument("--uncertainty " + path + ": validation.theory: " + t.status().message());
    if (r->theory && *r->theory != *t)
      return InvalidArgument("--theory " + std::string(aero::TheoryName(*r->theory)) + ": the uncertainty file " +
                             path + " was validated with theory " + *name);
    r->theory = *t;
  }
  return Status::Ok();
}

StatusOr<std::string> FormatValidatedUncertainty(const nlohmann::json& doc) {
  if (!doc.contains("validated_uncertainty") || !doc["validated_uncertainty"].is_object())
    return FailedPrecondition("--write-uncertainty: no validated uncertainty: " +
                              doc.value("validated_uncertainty_note", std::string("the result has none")));
  const nlohmann::json& v = doc["validated_uncertainty"];
  io::UncertaintyFile f;
  robust::UncertaintyModel& u = f.uncertainty;
  const int M = v["num_modes"].get<int>();
  AEROMU_ASSIGN_OR_RETURN(u.structure, jobs::ParseStructure(v["structure"].get<std::string>()));
  for (const nlohmann::json& c : v["coefficients"])
    u.coefficients.push_back({c["mode"].is_string() ? M : c["mode"].get<int>() - 1, c["term"].get<int>() - 1,
                              c["weight"].get<double>()});
  u.alpha = v["alpha"].get<double>();
  if (v.contains("alpha_table"))
    for (std::size_t i = 0; i < v["alpha_table"]["k"].size(); ++i)
      u.alpha_table.push_back({v["alpha_table"]["k"][i].get<double>(), v["alpha_table"]["alpha"][i].get<double>()});
  f.model = v["model"].get<std::string>();
  f.model_hash = v["model_hash"].get<std::string>();
  f.validation["theory"] = v["theory"].get<std::string>();
  f.validation["noise"] = v["noise"].get<std::string>();
  f.validation["points"] = v["points"].get<double>();
  for (const char* key : {"averages", "confidence", "alpha_required_lower_bound", "alpha_required_noise_free"})
    if (v.contains(key) && v[key].is_number()) f.validation[key] = v[key].get<double>();
  if (!u.alpha_table.empty()) f.validation["alpha_constant"] = u.alpha;  // the table's alternative
  return io::FormatUncertaintyFile(f, M);
}

}  // namespace aeromu::cli
