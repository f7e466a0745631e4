#pragma once
// `odam run --profile`: wall time per pipeline stage (detector, association, back-end, ...) and
// GPU time per network layer (dispatch), accumulated over the frames and written as a table
// and as JSON.
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "runtime/stream.h"

namespace odam::pipeline {

class RunProfile {
 public:
  // Wall time of one call of a stage.
  void add_stage(const std::string& stage, double ms);
  // The per-dispatch GPU times of one run of a network's stream, summed by dispatch name.
  void add_layers(const std::string& network, const std::vector<rt::DispatchTiming>& timings);

  nlohmann::ordered_json to_json() const;
  // Stages in first-seen order, then each network's 15 most expensive layers.
  std::string table() const;

  // Times the enclosing scope into a stage.
  class Scope {
   public:
    Scope(RunProfile& p, std::string stage) : p_(p), stage_(std::move(stage)), t0_(std::chrono::steady_clock::now()) {}
    ~Scope() {
      p_.add_stage(stage_, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count());
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    RunProfile& p_;
    std::string stage_;
    std::chrono::steady_clock::time_point t0_;
  };

 private:
  struct Total {
    size_t calls = 0;
    double ms = 0;
  };
  struct Network {
    std::vector<std::string> order;  // first-seen order of the layer names
    std::map<std::string, Total> layers;
    size_t runs = 0;
  };
  std::vector<std::string> stage_order_;
  std::map<std::string, Total> stages_;
  std::vector<std::string> network_order_;
  std::map<std::string, Network> networks_;
};

}  // namespace odam::pipeline
