#include "io/progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace freshflow::io {
std::string duration_text(double seconds) {
  const long total = std::lround(std::max(seconds, 0.0));  // whole seconds, then split
  if (total < 60) return fmt::format("{} s", total);
  if (total < 3600) return fmt::format("{} min {:02} s", total / 60, total % 60);
  const long minutes = std::lround(static_cast<double>(total) / 60.0);
  return fmt::format("{} h {:02} min", minutes / 60, minutes % 60);
}

Progress::Progress(double end_time, bool interactive, std::FILE* out)
    : end_time_(end_time), interactive_(interactive), out_(out) {}

void Progress::update(double time, long step) {
  const auto now = clock::now();
  if (first_step_ < 0) first_step_ = step;
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  if (since_print < (interactive_ ? 0.2 : 10.0)) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = (step - first_step_) / std::max(elapsed, 1e-9);
  const double fraction = std::clamp(time / end_time_, 0.0, 1.0);
  const double left = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (interactive_) {
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    fmt::print(out_, "\r[{}{}] t = {:.3f}/{:g} s  {:.1f} steps/s  {} left   ",
               std::string(filled, '='), std::string(width - filled, ' '), time, end_time_, rate,
               duration_text(left));
  } else {
    fmt::print(out_, "t = {:.3f}/{:g} s ({:.0f} %), step {}, {:.1f} steps/s, {} left\n", time,
               end_time_, 100 * fraction, step, rate, duration_text(left));
  }
  std::fflush(out_);
}

void Progress::finish(double time, long step) {
  const double elapsed = std::chrono::duration<double>(clock::now() - start_).count();
  fmt::print(out_, "{}done: t = {:.3f} s, {} steps in {}\n", interactive_ ? "\r" : "", time, step,
             duration_text(elapsed));
  std::fflush(out_);
}

}  // namespace freshflow::io
