// Running the built CLI (AEROBAT_CLI_PATH) as a child process, shared by the CLI tests that check its
// exit status and what it prints (cli_commands_test.cc, tune_cli_test.cc).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "test_support.h"

namespace aerobat::testing {

/// One run of the CLI: its exit status (-1 if it did not exit normally), standard output and error.
struct CliRun {
  int code = -1;
  std::string out, err;
};

/// Runs the built CLI with `args` (each quoted for the shell); standard output and error are captured
/// in the files stdout.txt and stderr.txt of `dir`.
inline CliRun run_cli(const std::filesystem::path& dir, const std::vector<std::string>& args) {
  auto quoted = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  const std::string out_path = (dir / "stdout.txt").string(), err_path = (dir / "stderr.txt").string();
  std::string command = quoted(AEROBAT_CLI_PATH);
  for (const std::string& a : args) command += " " + quoted(a);
  command += " > " + quoted(out_path) + " 2> " + quoted(err_path);
  const int status = std::system(command.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out_path);
  r.err = read_text(err_path);
  return r;
}

}  // namespace aerobat::testing
