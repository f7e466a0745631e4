#pragma once
// The odam command line: one function per verb, a shared option parser, and the exit codes of
// docs/design.md (0 success, 2 bad input or unavailable device, 1 an internal failure).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace odam::rt {
class Device;
}

namespace odam::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// The largest --short-side / --max-size: DETR's released input is 800 / 1333, and a side of
// 100000 asked the device for 22.5 GB.
constexpr int kMaxDetectorInputSide = 2048;
// The largest --repeat of the timing verbs (bench, demo, profile): medians settle within tens of
// runs, and a typo of 10^9 runs would print nothing for days.
constexpr int kMaxRepeat = 1000;

// --name value / --flag options and positional arguments, checked against what a verb knows.
struct Args {
  std::map<std::string, std::string> options;
  std::vector<std::string> positional;
  bool has(const std::string& k) const { return options.count(k) != 0; }
  std::string get(const std::string& k, const std::string& fallback = "") const;
  int get_int(const std::string& k, int fallback) const;
  // get_int, and std::invalid_argument unless the value is at least 1.
  uint32_t get_positive(const std::string& k, uint32_t fallback) const;
  // get_int, and std::invalid_argument "--k expects an integer from lo to hi" when the given
  // value lies outside [lo, hi] (the fallback is not checked): for counts and sizes where a typo
  // would otherwise allocate gigabytes or run for hours.
  int get_int_in(const std::string& k, int fallback, int lo, int hi) const;
  // A real number in [lo, hi], else std::invalid_argument "--k expects <range>, got '...'".
  double get_real(const std::string& k, double fallback, double lo, double hi, const char* range) const;
};
// "a,b,,c" -> {"a", "b", "", "c"}: the items of a comma-separated option value, empty ones kept
// so that callers can refuse them.
std::vector<std::string> comma_list(const std::string& value);

// "a" or "a, ...": the first of some names and whether there are more, for one-line messages.
std::string first_of(const std::vector<std::string>& names);

// `flags` take no value; `valued` take one. Throws std::invalid_argument on anything else.
Args parse(const std::vector<std::string>& argv, const std::vector<std::string>& flags,
           const std::vector<std::string>& valued);

// kExitOk, or kExitFailure after one line on stderr when the Vulkan validation layer reported
// anything on `device` (every verb that runs on the device ends with it).
int validation_status(const rt::Device& device, const char* verb);

int cmd_devices(const std::vector<std::string>& argv);
int cmd_demo(const std::vector<std::string>& argv);
int cmd_bench(const std::vector<std::string>& argv);
// The `associate` part of odam bench (tools/odam/bench_associate.cpp).
int bench_associate(const Args& a, int repeats);
int cmd_detect(const std::vector<std::string>& argv);
int cmd_profile(const std::vector<std::string>& argv);
int cmd_eval(const std::vector<std::string>& argv);
int cmd_view(const std::vector<std::string>& argv);
int cmd_associate(const std::vector<std::string>& argv);
int cmd_synth(const std::vector<std::string>& argv);
int cmd_oracle(const std::vector<std::string>& argv);
int cmd_gt_from_scan2cad(const std::vector<std::string>& argv);
int cmd_fit(const std::vector<std::string>& argv);
int cmd_run(const std::vector<std::string>& argv);
int cmd_ablate(const std::vector<std::string>& argv);
int cmd_batch(const std::vector<std::string>& argv);
// The `fit` part of odam bench (tools/odam/bench_fit.cpp).
int bench_fit(const Args& a, int repeats);

}  // namespace odam::cli
