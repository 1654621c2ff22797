#pragma once
// Running the built `freshflow` program from tests, as a user would, in a scratch directory.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace freshflow::testing {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// A fresh directory under the system temp directory, removed with everything in it.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("freshflow_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  /// Writes a file in the directory and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& content) const {
    std::ofstream(path_ / name, std::ios::binary) << content;
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

struct CliResult {
  int code = -1;
  std::string out;
  std::string err;
};

/// Runs `freshflow ARGS` with standard output and error captured.
inline CliResult run_freshflow(const std::string& args, const ScratchDir& scratch) {
  const auto out = scratch / "stdout.txt";
  const auto err = scratch / "stderr.txt";
  const std::string command = std::string(FRESHFLOW_BINARY) + " " + args + " >" + out.string() +
                              " 2>" + err.string() + " </dev/null";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

inline std::string source_path(const std::string& relative) {
  return std::string(FRESHFLOW_SOURCE_DIR) + "/" + relative;
}

inline nlohmann::json read_json(const std::filesystem::path& p) {
  return nlohmann::json::parse(slurp(p));
}

/// Runs the case file `file` (relative to the source tree) into SCRATCH/run on one thread with
/// `extra` flags, expects it to exit 0, and returns its summary.json.
inline nlohmann::json run_case_summary(const std::string& file, const std::string& extra,
                                       const ScratchDir& scratch) {
  const auto result = run_freshflow(
      "run " + source_path(file) + " --out " + (scratch / "run").string() + " --threads 1 " + extra,
      scratch);
  EXPECT_EQ(result.code, 0) << result.err;
  return read_json(scratch / "run" / "summary.json");
}

}  // namespace freshflow::testing
