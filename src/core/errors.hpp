#pragma once
// The two kinds of failure a user sees, each with its exit code (docs/architecture.md, "Exit
// codes").

#include <stdexcept>
#include <string>

namespace freshflow {

/// Bad input: a case-file key, a command-line flag or a file the user gave. Exit code 2.
/// The message names the key (or flag) and says why, with units where they help.
class InputError : public std::runtime_error {
 public:
  InputError(std::string key, const std::string& reason)
      : std::runtime_error(key.empty() ? reason : key + ": " + reason), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// A run that went wrong: instability, a solver that did not converge, a particle that left the
/// domain. Exit code 3. The message says what, when (step, time) and where (particle, position).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitRunFailed = 3;
inline constexpr int kExitSigint = 130;
inline constexpr int kExitSigterm = 143;

}  // namespace freshflow
