#include "host/pipeline/run_profile.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace odam::pipeline {

void RunProfile::add_stage(const std::string& stage, double ms) {
  if (!stages_.count(stage)) stage_order_.push_back(stage);
  Total& t = stages_[stage];
  ++t.calls;
  t.ms += ms;
}

void RunProfile::add_layers(const std::string& network, const std::vector<rt::DispatchTiming>& timings) {
  if (!networks_.count(network)) network_order_.push_back(network);
  Network& n = networks_[network];
  ++n.runs;
  for (const auto& d : timings) {
    if (!n.layers.count(d.name)) n.order.push_back(d.name);
    Total& t = n.layers[d.name];
    ++t.calls;
    t.ms += d.gpu_ms;
  }
}

nlohmann::ordered_json RunProfile::to_json() const {
  nlohmann::ordered_json j;
  j["stages"] = nlohmann::ordered_json::array();
  for (const auto& s : stage_order_) {
    const Total& t = stages_.at(s);
    j["stages"].push_back({{"name", s}, {"calls", t.calls}, {"total_ms", t.ms}, {"mean_ms", t.ms / double(t.calls)}});
  }
  j["networks"] = nlohmann::ordered_json::object();
  for (const auto& name : network_order_) {
    const Network& n = networks_.at(name);
    nlohmann::ordered_json layers = nlohmann::ordered_json::array();
    for (const auto& l : n.order) {
      const Total& t = n.layers.at(l);
      layers.push_back(
          {{"name", l}, {"calls", t.calls}, {"total_gpu_ms", t.ms}, {"mean_gpu_ms", t.ms / double(t.calls)}});
    }
    j["networks"][name] = {{"runs", n.runs}, {"layers", std::move(layers)}};
  }
  return j;
}

std::string RunProfile::table() const {
  std::string out;
  char line[256];
  double total = 0;
  for (const auto& s : stage_order_) total += stages_.at(s).ms;
  std::snprintf(line, sizeof line, "%-30s %8s %12s %10s %7s\n", "stage", "calls", "total ms", "mean ms", "share");
  out += line;
  for (const auto& s : stage_order_) {
    const Total& t = stages_.at(s);
    std::snprintf(line, sizeof line, "%-30s %8zu %12.1f %10.2f %6.1f%%\n", s.c_str(), t.calls, t.ms,
                  t.ms / double(t.calls), total > 0 ? 100 * t.ms / total : 0.0);
    out += line;
  }
  for (const auto& name : network_order_) {
    const Network& n = networks_.at(name);
    std::vector<std::pair<double, std::string>> by_time;
    double gpu = 0;
    for (const auto& [l, t] : n.layers) {
      by_time.push_back({t.ms, l});
      gpu += t.ms;
    }
    std::sort(by_time.rbegin(), by_time.rend());
    std::snprintf(line, sizeof line, "\n%s: %zu runs, %.2f GPU ms per run; most expensive layers:\n", name.c_str(),
                  n.runs, n.runs ? gpu / double(n.runs) : 0.0);
    out += line;
    for (size_t i = 0; i < by_time.size() && i < 15; ++i) {
      std::snprintf(line, sizeof line, "  %-56s %10.3f ms/run %6.1f%%\n", by_time[i].second.c_str(),
                    by_time[i].first / double(n.runs), gpu > 0 ? 100 * by_time[i].first / gpu : 0.0);
      out += line;
    }
  }
  return out;
}

}  // namespace odam::pipeline
