#include "host/pipeline/progress.h"

#include <unistd.h>

namespace odam::pipeline {

Progress::Progress(std::string label, size_t total, std::FILE* out)
    : label_(std::move(label)),
      total_(total),
      out_(out),
      tty_(isatty(fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()) {}

double Progress::frames_per_second() const {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return s > 0 ? double(done_) / s : 0;
}

void Progress::print(const std::string& extra) {
  constexpr int kWidth = 30;
  const int filled = total_ ? int(kWidth * done_ / total_) : kWidth;
  std::string bar(size_t(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(out_, "%s%s [%s] %zu/%zu frames, %.1f frames/s%s%s", tty_ ? "\r" : "", label_.c_str(), bar.c_str(),
               done_, total_, frames_per_second(), extra.empty() ? "" : ", ", extra.c_str());
  if (!tty_) std::fputc('\n', out_);
  std::fflush(out_);
}

void Progress::step(const std::string& extra) {
  ++done_;
  const size_t decile = total_ ? 10 * done_ / total_ : 10;
  if (tty_ || decile > last_decile_) print(extra);
  last_decile_ = decile;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (tty_) std::fputc('\n', out_);
}

}  // namespace odam::pipeline
