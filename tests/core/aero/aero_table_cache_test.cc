// Tests of the byte-bounded LRU cache of aerodynamic tables
// (core/aero/aero_table_cache.h). Source for every expectation: the header's
// contract (hits/misses, LRU eviction by bytes, one build per key under
// concurrent callers, failed builds not cached). All checks are exact counts.
#include "core/aero/aero_table_cache.h"

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace aeromu::aero {
namespace {

// A small real table: 2 elements, 1 hand-made mode (w = y^2), 4 k points.
StatusOr<AeroTable> SmallTable(int k_points = 4) {
  structure::WingStructure wing;
  wing.semispan = 1.0;
  structure::Station s;
  s.chord = 0.2;
  s.elastic_axis = 0.3;
  s.y = 0.0;
  wing.stations.push_back(s);
  s.y = 1.0;
  wing.stations.push_back(s);
  structure::ModalModel modal;
  modal.node_y = Eigen::Vector3d(0.0, 0.5, 1.0);
  modal.omega = Eigen::VectorXd::Constant(1, 10.0);
  modal.Phi = Eigen::MatrixXd::Zero(6, 1);
  modal.Phi(0, 0) = 0.25;  // w(0.5)
  modal.Phi(1, 0) = 1.0;   // w'(0.5)
  modal.Phi(3, 0) = 1.0;   // w(1)
  modal.Phi(4, 0) = 2.0;   // w'(1)
  AeroSettings settings;
  settings.k_points = k_points;
  return AeroTable::Build(wing, modal, settings);
}

TEST(AeroTableCache, HitsAndMisses) {
  AeroTableCache cache;
  int builds = 0;
  auto build = [&] {
    ++builds;
    return SmallTable();
  };
  auto t1 = cache.GetOrBuild("goland", build);
  auto t2 = cache.GetOrBuild("goland", build);
  auto t3 = cache.GetOrBuild("other", build);
  ASSERT_TRUE(t1.ok() && t2.ok() && t3.ok());
  EXPECT_EQ(t1->get(), t2->get());
  EXPECT_NE(t1->get(), t3->get());
  EXPECT_EQ(builds, 2);
  const auto st = cache.stats();
  EXPECT_EQ(st.hits, 1u);
  EXPECT_EQ(st.misses, 2u);
  EXPECT_EQ(st.entries, 2u);
  EXPECT_EQ(st.bytes, 2 * (*t1)->MemoryBytes());
}

TEST(AeroTableCache, EvictsLeastRecentlyUsedByBytes) {
  const std::size_t one = SmallTable()->MemoryBytes();
  AeroTableCache cache(2 * one + one / 2);  // room for two tables
  int builds = 0;
  auto build = [&] {
    ++builds;
    return SmallTable();
  };
  ASSERT_TRUE(cache.GetOrBuild("a", build).ok());
  ASSERT_TRUE(cache.GetOrBuild("b", build).ok());
  ASSERT_TRUE(cache.GetOrBuild("a", build).ok());  // a is now the newest
  auto keep_c = cache.GetOrBuild("c", build);      // evicts b
  ASSERT_TRUE(keep_c.ok());
  EXPECT_EQ(builds, 3);
  auto st = cache.stats();
  EXPECT_EQ(st.entries, 2u);
  EXPECT_LE(st.bytes, 2 * one + one / 2);
  ASSERT_TRUE(cache.GetOrBuild("a", build).ok());  // still cached
  EXPECT_EQ(builds, 3);
  ASSERT_TRUE(cache.GetOrBuild("b", build).ok());  // was evicted: rebuilt (evicts c)
  EXPECT_EQ(builds, 4);
  st = cache.stats();
  EXPECT_EQ(st.hits, 2u);
  EXPECT_EQ(st.misses, 4u);
  EXPECT_EQ(st.entries, 2u);
  // An evicted table stays valid for whoever holds it.
  EXPECT_TRUE((*keep_c)->Evaluate(1.0).ok());

  // A table larger than the whole bound is returned but not kept.
  AeroTableCache tiny(one / 2);
  auto big = tiny.GetOrBuild("big", build);
  ASSERT_TRUE(big.ok());
  EXPECT_EQ(tiny.stats().entries, 0u);
  EXPECT_EQ(tiny.stats().bytes, 0u);
}

TEST(AeroTableCache, ConcurrentCallersShareOneBuild) {
  AeroTableCache cache;
  std::atomic<int> builds{0};
  auto build = [&] {
    builds.fetch_add(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return SmallTable();
  };
  constexpr int kThreads = 8;
  std::vector<const AeroTable*> got(kThreads, nullptr);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      auto r = cache.GetOrBuild("same", build);
      if (r.ok()) got[i] = r->get();
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(builds.load(), 1);
  for (int i = 0; i < kThreads; ++i) {
    EXPECT_NE(got[i], nullptr);
    EXPECT_EQ(got[i], got[0]);
  }
  const auto st = cache.stats();
  EXPECT_EQ(st.misses, 1u);
  EXPECT_EQ(st.hits, static_cast<std::size_t>(kThreads - 1));
  EXPECT_EQ(st.entries, 1u);
}

TEST(AeroTableCache, FailedBuildIsNotCached) {
  AeroTableCache cache;
  int builds = 0;
  auto failing = [&]() -> StatusOr<AeroTable> {
    ++builds;
    return NumericalIssue("singular");
  };
  auto r1 = cache.GetOrBuild("k", failing);
  ASSERT_FALSE(r1.ok());
  EXPECT_EQ(r1.status().code(), StatusCode::kNumericalIssue);
  auto r2 = cache.GetOrBuild("k", failing);
  EXPECT_FALSE(r2.ok());
  EXPECT_EQ(builds, 2);
  EXPECT_EQ(cache.stats().entries, 0u);
  EXPECT_EQ(cache.stats().bytes, 0u);
  // A later successful build of the same key is cached.
  auto ok = cache.GetOrBuild("k", [] { return SmallTable(); });
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(cache.stats().entries, 1u);

  // Concurrent waiters on a failing build all see the error; nothing is cached.
  std::atomic<int> slow_builds{0};
  auto slow_fail = [&]() -> StatusOr<AeroTable> {
    slow_builds.fetch_add(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return NumericalIssue("late failure");
  };
  std::vector<std::thread> threads;
  std::atomic<int> errors{0};
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&] {
      if (!cache.GetOrBuild("bad", slow_fail).ok()) errors.fetch_add(1);
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(errors.load(), 4);
  EXPECT_GE(slow_builds.load(), 1);
  EXPECT_EQ(cache.stats().entries, 1u);
}

// A build that throws does not leave waiters hanging: it is reported as kInternal.
TEST(AeroTableCache, ThrowingBuildBecomesInternalError) {
  AeroTableCache cache;
  auto r = cache.GetOrBuild("x", []() -> StatusOr<AeroTable> { throw std::runtime_error("boom"); });
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInternal);
  EXPECT_EQ(cache.stats().entries, 0u);
}

}  // namespace
}  // namespace aeromu::aero
