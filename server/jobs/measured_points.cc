#include "server/jobs/measured_points.h"

#include "core/io/measured_frf.h"

namespace aeromu::jobs {

StatusOr<std::vector<MeasuredPoint>> ParseMeasuredPoints(const std::string& csv, const std::string& source) {
  AEROMU_ASSIGN_OR_RETURN(const std::vector<io::MeasuredFrfRow> rows, io::ParseMeasuredFrf(csv, source));
  std::vector<MeasuredPoint> points;
  points.reserve(rows.size());
  for (const io::MeasuredFrfRow& row : rows)
    points.push_back({row.speed_m_s, row.frequency_hz, row.sensor, row.re, row.im});
  return points;
}

}  // namespace aeromu::jobs
