#pragma once
// The files of `odam associate` (docs/associator.md): IN.json {"tracks": [[obs79, ...], ...],
// "detections": [obs79, ...]} and OUT.json {"log_assignment": (m+1) x (n+1), "matches": [...]}.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "host/associator/associator.h"

namespace odam::associator {

struct Problem {
  std::vector<Track> tracks;
  std::vector<Observation> detections;
};

// Throws Error (one line, naming `origin` and the offending entry) unless every observation is
// 79 finite numbers, there is at least one track and one detection, and no track is empty.
Problem problem_from_json(const nlohmann::json& j, const std::string& origin);
Problem read_problem(const std::string& path);

nlohmann::json result_to_json(const LogAssignment& z, const std::vector<int>& matches);

}  // namespace odam::associator
