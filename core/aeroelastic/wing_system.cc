#include "core/aeroelastic/wing_system.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/aero/strip_theory.h"
#include "core/aeroelastic/physical_effects.h"
#include "core/aeroelastic/pk_method.h"
#include "core/aeroelastic/tunnel_blockage.h"
#include "core/structure/modal_analysis.h"

namespace aeromu::aeroelastic {

double RequiredKMax(const structure::ModalModel& modal, double b_ref, double min_speed_m_s,
                    double max_omega) {
  const double top = modal.omega.size() ? modal.omega.maxCoeff() : 0.0;
  const double omega = std::max(1.5 * top, max_omega);
  return min_speed_m_s > 0.0 ? omega * b_ref / min_speed_m_s : 0.0;
}

StatusOr<structure::ModalModel> BuildModalModel(const WingModel& model) {
  return structure::ComputeModalModel(model.structure);
}

StatusOr<WingSystem> BuildWingSystem(const WingModel& model, const std::string& cache_key,
                                     aero::AeroTableCache* cache, const WingSystemOptions& options) {
  WingSystem ws;
  if (model.actuator) AEROMU_RETURN_IF_ERROR(model.actuator->Validate());
  AEROMU_ASSIGN_OR_RETURN(ws.modal, BuildModalModel(model));
  aero::AeroSettings settings = model.aero;
  if (options.theory) settings.theory = *options.theory;
  // Tables are cached on a coarse k_max ladder so that nearby jobs share one.
  const double b_ref = aero::ReferenceSemichord(settings, model.structure);  // the table's b_ref
  // Every table reaches the p-k start speed (PkStartSpeed), so that the
  // branches start at the same speed whatever the job's own speeds are.
  // Blockage asks the table for k_eff = k / sqrt(1 + dq).
  const double k_need = std::max(
      settings.k_max, std::max(kPkStartReducedFrequency,
                               RequiredKMax(ws.modal, b_ref, options.min_speed_m_s, options.max_omega)) /
                          std::sqrt(1.0 + settings.blockage));
  double k_table = settings.k_max;
  while (k_table < k_need) k_table *= 2.0;
  std::ostringstream key;
  key << cache_key << "|" << aero::TheoryName(settings.theory) << "|kmax=" << k_table;
  auto build = [&]() {
    return aero::AeroTable::Build(model.structure, ws.modal, settings, k_table, options.parallel_for);
  };
  if (cache) {
    AEROMU_ASSIGN_OR_RETURN(ws.table, cache->GetOrBuild(key.str(), build));
  } else {
    AEROMU_ASSIGN_OR_RETURN(aero::AeroTable t, build());
    ws.table = std::make_shared<const aero::AeroTable>(std::move(t));
  }
  AeroelasticSystem& s = ws.system;
  s.Omega = ws.modal.omega;
  s.zeta = ws.modal.zeta;
  s.actuator = model.actuator;
  if (std::any_of(model.structure.sensors.begin(), model.structure.sensors.end(),
                  [](const structure::Sensor& x) { return x.delay_s != 0.0; })) {
    s.sensor_delay_s.resize(static_cast<Eigen::Index>(model.structure.sensors.size()));
    for (std::size_t j = 0; j < model.structure.sensors.size(); ++j)
      s.sensor_delay_s(static_cast<Eigen::Index>(j)) = model.structure.sensors[j].delay_s;
  }
  if (std::any_of(model.structure.sensors.begin(), model.structure.sensors.end(),
                  [](const structure::Sensor& x) { return x.delay_spread_s != 0.0; })) {
    s.sensor_delay_spread_s.resize(static_cast<Eigen::Index>(model.structure.sensors.size()));
    for (std::size_t j = 0; j < model.structure.sensors.size(); ++j)
      s.sensor_delay_spread_s(static_cast<Eigen::Index>(j)) = model.structure.sensors[j].delay_spread_s;
  }
  s.f = ws.modal.f;
  s.C = ws.modal.C;
  s.sensor_names = ws.modal.sensor_names;
  s.density = settings.density;
  s.b_ref = ws.table->b_ref();
  s.k_max = ws.table->k_max();
  std::shared_ptr<const aero::AeroTable> table = ws.table;
  s.aero = [table](double k) { return table->Evaluate(k); };
  if (table->theory() == aero::Theory::kLiftingLine)
    s.decomposition = [table](double k) { return table->EvaluateDecomposition(k); };
  AEROMU_RETURN_IF_ERROR(ApplyBlockage(settings.blockage, &s));
  ws.effects = ActiveEffects(model);
  if (settings.theory == aero::Theory::kStrip)  // 2-D strips have no tip for a plate to act on
    std::erase_if(ws.effects, [](const auto& e) { return e.first == "aero.end_plate_height"; });
  return ws;
}

}  // namespace aeromu::aeroelastic
