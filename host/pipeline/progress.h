#pragma once
// A progress bar on stderr with frames per second: redrawn in place on a terminal; otherwise one
// line every 10%, or after 10 s without one (so CI logs stay short, and long work still shows
// that it moves).
#include <chrono>
#include <cstdio>
#include <string>

namespace odam::pipeline {

class Progress {
 public:
  // `unit` names what is counted ("frames", "objects").
  Progress(std::string label, size_t total, std::string unit = "frames", std::FILE* out = stderr);
  // After each item; `extra` is shown after the rate (e.g. "12 objects").
  void step(const std::string& extra = "");
  void finish();
  double frames_per_second() const;

 private:
  void print(const std::string& extra);

  std::string label_, unit_;
  size_t total_ = 0, done_ = 0, last_decile_ = 0;
  std::FILE* out_;
  bool tty_ = false, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_line_;
};

}  // namespace odam::pipeline
