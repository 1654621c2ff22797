#pragma once
// Progress of a run: a bar on a terminal (simulated time, steps/s, time left), plain lines
// every few seconds otherwise (a log file, CI).

#include <chrono>
#include <cstdio>
#include <string>

namespace freshflow::io {

/// A duration for people: "42 s", "1 min 48 s", "2 h 05 min" (rounded to the unit shown).
std::string duration_text(double seconds);

class Progress {
 public:
  /// `interactive` is usually isatty(stderr).
  Progress(double end_time, bool interactive, std::FILE* out = stderr);
  void update(double time, long step);
  void finish(double time, long step);

 private:
  using clock = std::chrono::steady_clock;
  double end_time_;
  bool interactive_;
  std::FILE* out_;
  clock::time_point start_ = clock::now();
  clock::time_point last_print_ = start_;
  long first_step_ = -1;
};

}  // namespace freshflow::io
