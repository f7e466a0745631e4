#pragma once
// A progress bar on stderr with frames per second: redrawn in place on a terminal, one line
// every 10% otherwise (so CI logs stay short).
#include <chrono>
#include <cstdio>
#include <string>

namespace odam::pipeline {

class Progress {
 public:
  Progress(std::string label, size_t total, std::FILE* out = stderr);
  // After each frame; `extra` is shown after the rate (e.g. "12 objects").
  void step(const std::string& extra = "");
  void finish();
  double frames_per_second() const;

 private:
  void print(const std::string& extra);

  std::string label_;
  size_t total_ = 0, done_ = 0, last_decile_ = 0;
  std::FILE* out_;
  bool tty_ = false, finished_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace odam::pipeline
