// Runs the `aeromu` CLI binary (compile definition AEROMU_CLI) in a shell and
// captures its exit code, stdout and stderr. For tests only.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace aeromu::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// `env_prefix` goes before the binary (e.g. "env -u CYCLONEDDS_URI ").
inline CliRun RunCli(const std::string& args, const std::string& env_prefix = "") {
  // One stderr file per call: CTest runs the cases of a binary as parallel processes.
  static int calls = 0;
  const std::string err_file = ::testing::TempDir() + "/aeromu_cli_stderr." + std::to_string(::getpid()) + "." +
                               std::to_string(++calls) + ".txt";
  const std::string cmd = env_prefix + AEROMU_CLI + " " + args + " 2>" + err_file;
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* e = std::fopen(err_file.c_str(), "r")) {
    while ((n = std::fread(buf.data(), 1, buf.size(), e)) > 0) r.err.append(buf.data(), n);
    std::fclose(e);
  }
  std::remove(err_file.c_str());
  return r;
}

}  // namespace aeromu::testing
