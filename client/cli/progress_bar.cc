#include "client/cli/progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <algorithm>

namespace aeromu::cli {

using Clock = std::chrono::steady_clock;

ProgressBar::ProgressBar(bool enabled, std::chrono::milliseconds delay)
    : enabled_(enabled && isatty(STDERR_FILENO) == 1), delay_(delay) {}

ProgressBar::~ProgressBar() { Clear(); }

void ProgressBar::Update(const client::Progress& progress) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mu_);
  last_ = progress;
  DrawLocked(false);
}

void ProgressBar::Tick() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mu_);
  DrawLocked(false);
}

void ProgressBar::Clear() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mu_);
  if (visible_) std::fprintf(stderr, "\r%-78s\r", "");
  std::fflush(stderr);
  visible_ = false;
}

void ProgressBar::DrawLocked(bool force) {
  const Clock::time_point now = Clock::now();
  if (now - start_ < delay_) return;
  if (!force && visible_ && now - drawn_at_ < std::chrono::milliseconds(100)) return;
  drawn_at_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  constexpr int kWidth = 30;
  if (last_.total > 0) {
    const double f = std::min(1.0, static_cast<double>(last_.done) / static_cast<double>(last_.total));
    const int filled = static_cast<int>(f * kWidth);
    char bar[kWidth + 3];
    bar[0] = '[';
    for (int i = 0; i < kWidth; ++i) bar[1 + i] = i < filled ? '#' : '.';
    bar[kWidth + 1] = ']';
    bar[kWidth + 2] = '\0';
    std::fprintf(stderr, "\r%s %3d%% %llu/%llu points, %u/%u chunks, %.1f s ", bar,
                 static_cast<int>(100.0 * f), static_cast<unsigned long long>(last_.done),
                 static_cast<unsigned long long>(last_.total), last_.chunks_done, last_.chunk_count, elapsed);
  } else {
    std::fprintf(stderr, "\rwaiting for a server / running ... %.1f s ", elapsed);
  }
  std::fflush(stderr);
  visible_ = true;
}

}  // namespace aeromu::cli
