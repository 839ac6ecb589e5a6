// tests/support/cli_fixture.hpp — run the `irme` binary as a user does, in a scratch directory.
//
// CliTest gives each test its own empty directory (removed afterwards), helpers to write and
// read files there, and run("<args>") which runs IRME_CLI_PATH with stdout and stderr captured.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace irme::test {

struct CliRun {
  int code = -1;    // exit status, -1 if the process did not exit normally
  std::string out;  // standard output
  std::string err;  // standard error
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("irme_cli_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
  nlohmann::json json_of(const std::string& name) const { return nlohmann::json::parse(slurp(path(name))); }

  // Runs `irme <args>` (args are passed through the shell as written).
  CliRun run(const std::string& args) const {
    const std::string cmd = std::string("'") + IRME_CLI_PATH + "' " + args + " >'" + path(".stdout") + "' 2>'" +
                            path(".stderr") + "' </dev/null";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(path(".stdout")), slurp(path(".stderr"))};
  }

  std::filesystem::path dir_;
};

}  // namespace irme::test
