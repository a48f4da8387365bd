#include "client/cli/submit.h"

#include <chrono>
#include <cstdlib>

#include "client/cli/progress_bar.h"
#include "client/client.h"

namespace aeromu::cli {

namespace {

// Embedded unless a server, a DDS configuration or CYCLONEDDS_URI is given.
client::ClientOptions ClientOptionsFor(const WhereArgs& a) {
  client::ClientOptions o;
  const char* uri = std::getenv("CYCLONEDDS_URI");
  o.embedded = a.server.empty() && a.dds_config.empty() && (uri == nullptr || *uri == '\0');
  o.dds_config = a.dds_config;
  o.domain = a.domain;
  o.embedded_threads = a.embedded_threads;
  return o;
}

}  // namespace

StatusOr<nlohmann::json> SubmitAndWait(const jobs::JobRequest& req, const WhereArgs& a, const std::string& name) {
  auto client = client::Client::Create(ClientOptionsFor(a));
  if (!client.ok()) {
    const Status& s = client.status();
    return Status(s.code(), (a.dds_config.empty() ? std::string() : "--dds-config " + a.dds_config + ": ") +
                                s.message());
  }
  const std::string where = client->embedded() ? "on the embedded local server" : "on the DDS servers";
  ProgressBar bar(true, name + " " + where);
  client::SubmitOptions so;
  so.target = a.server.empty() ? client::kAutoTarget : a.server;
  so.timeout = std::chrono::milliseconds(static_cast<int64_t>(a.timeout_s * 1000.0));
  so.max_chunks = a.chunks;
  so.on_progress = [&bar](const client::Progress& p) { bar.Update(p); };
  auto handle = client->Submit(req, so);
  if (!handle.ok()) return handle.status();
  // Wait in slices so the bar's clock ticks; the job's own timeout bounds this.
  StatusOr<nlohmann::json> result = Status(StatusCode::kInternal, "unset");
  for (;;) {
    result = handle->WaitDocument(std::chrono::steady_clock::now() + std::chrono::milliseconds(200));
    if (result.ok()) break;
    if (handle->done()) {
      result = handle->WaitDocument(std::chrono::steady_clock::time_point::max());  // the job's own status
      break;
    }
    bar.Tick();
  }
  bar.Clear();
  if (!result.ok()) {
    const Status& s = result.status();
    if (s.code() == StatusCode::kDeadlineExceeded && !client->embedded())
      return Status(s.code(), s.message() + " (--server " + so.target + ", --timeout " +
                                  std::to_string(static_cast<int>(a.timeout_s)) + " s)");
    return s;
  }
  return result;
}

}  // namespace aeromu::cli
