#include "host/pipeline/progress.h"

#include <unistd.h>

namespace odam::pipeline {

Progress::Progress(std::string label, size_t total, std::string unit, std::FILE* out)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      out_(out),
      tty_(isatty(fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_line_(start_) {}

double Progress::frames_per_second() const {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return s > 0 ? double(done_) / s : 0;
}

void Progress::print(const std::string& extra) {
  constexpr int kWidth = 30;
  const int filled = total_ ? int(kWidth * done_ / total_) : kWidth;
  std::string bar(size_t(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(out_, "%s%s [%s] %zu/%zu %s, %.1f %s/s%s%s", tty_ ? "\r" : "", label_.c_str(), bar.c_str(), done_,
               total_, unit_.c_str(), frames_per_second(), unit_.c_str(), extra.empty() ? "" : ", ", extra.c_str());
  if (!tty_) std::fputc('\n', out_);
  std::fflush(out_);
  last_line_ = std::chrono::steady_clock::now();
}

void Progress::step(const std::string& extra) {
  ++done_;
  const size_t decile = total_ ? 10 * done_ / total_ : 10;
  constexpr std::chrono::seconds kQuietAtMost{10};
  if (tty_ || decile > last_decile_ || std::chrono::steady_clock::now() - last_line_ >= kQuietAtMost) print(extra);
  last_decile_ = decile;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (tty_) std::fputc('\n', out_);
}

}  // namespace odam::pipeline
