#include "core/aero/dlm/lattice_cache.h"

namespace aeromu::dlm {
std::vector<double> LatticeCache::Key(const Lattice& l) {
  std::vector<double> g;
  g.reserve(l.boxes.size() * 14 + 2 * l.images.size() + 1);
  for (const Box& b : l.boxes) {
    for (const Eigen::Vector3d* v : {&b.A, &b.B, &b.colloc, &b.normal}) g.insert(g.end(), v->data(), v->data() + 3);
    g.push_back(b.chord);
    g.push_back(b.area);
  }
  g.push_back(static_cast<double>(l.images.size()));
  for (const SpanImage& i : l.images) {
    g.push_back(i.sign_y);
    g.push_back(i.shift_y);
  }
  return g;
}

LatticeCache& LatticeCache::Shared() {
  static LatticeCache cache(std::size_t{256} << 20);
  return cache;
}

std::shared_ptr<const LatticeCache::Entry> LatticeCache::Find(const std::vector<double>& geometry, double nu) const {
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& e : entries_)
    if (e->nu == nu && e->geometry == geometry) return e;
  return nullptr;
}

void LatticeCache::Insert(std::shared_ptr<const Entry> e) {
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& x : entries_)
    if (x->nu == e->nu && x->geometry == e->geometry) return;  // another thread was first
  if (e->bytes > max_bytes_) return;
  while (!entries_.empty() && bytes_ + e->bytes > max_bytes_) {
    bytes_ -= entries_.front()->bytes;
    entries_.pop_front();
  }
  bytes_ += e->bytes;
  entries_.push_back(std::move(e));
}

StatusOr<std::shared_ptr<const InfluenceModel>> LatticeCache::Influence(const std::vector<double>& g,
                                                                       const Lattice& lattice) {
  if (auto e = Find(g, -1.0)) return e->influence;
  AEROMU_ASSIGN_OR_RETURN(InfluenceModel inf, InfluenceModel::Create(lattice));
  auto e = std::make_shared<Entry>();
  const auto n = static_cast<std::size_t>(inf.size());
  e->influence = std::make_shared<const InfluenceModel>(std::move(inf));
  e->bytes = g.size() * sizeof(double) + n * n * sizeof(double) * 4;  // D0 and the kernel terms, about
  e->geometry = g;
  Insert(e);
  return e->influence;
}

std::shared_ptr<const AicFactor> LatticeCache::Factor(const std::vector<double>& g, const InfluenceModel& influence,
                                                      double nu) {
  if (auto e = Find(g, nu)) return e->factor;
  auto e = std::make_shared<Entry>();
  e->nu = nu;
  e->factor = std::make_shared<const AicFactor>(influence.Aic(nu));
  const auto n = static_cast<std::size_t>(influence.size());
  e->bytes = g.size() * sizeof(double) + n * n * sizeof(std::complex<double>) + n * sizeof(int);
  e->geometry = g;
  Insert(e);
  return e->factor;
}

std::size_t LatticeCache::bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return bytes_;
}

std::size_t LatticeCache::entries() const {
  std::lock_guard<std::mutex> lock(mu_);
  return entries_.size();
}

}  // namespace aeromu::dlm
