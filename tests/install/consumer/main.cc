// Uses the installed aeromu::client: an embedded job, and the DDS path's
// refusal to run without a Cyclone configuration. Exit 0 on success.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "client/client.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  std::ifstream in(argv[1]);
  std::stringstream model;
  model << in.rdbuf();

  aeromu::client::ClientOptions options;
  options.embedded = true;
  auto client = aeromu::client::Client::Create(options);
  if (!client.ok()) return 3;
  aeromu::jobs::JobRequest request;
  request.kind = aeromu::jobs::JobKind::kModes;
  request.model_toml = model.str();
  auto handle = client->Submit(request);
  if (!handle.ok()) return 4;
  auto json = handle->Wait();
  if (!json.ok()) {
    std::fprintf(stderr, "%s\n", json.status().message().c_str());
    return 5;
  }
  std::printf("%s\n", json->substr(0, 60).c_str());

  unsetenv("CYCLONEDDS_URI");
  aeromu::client::ClientOptions dds;  // no configuration: must fail, never use Cyclone's default
  auto none = aeromu::client::Client::Create(dds);
  if (none.ok() || none.status().code() != aeromu::StatusCode::kFailedPrecondition) return 6;
  return 0;
}
