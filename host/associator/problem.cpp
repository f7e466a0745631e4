#include "host/associator/problem.h"

#include <cmath>

#include "host/core/error.h"
#include "host/io/json_fields.h"

namespace odam::associator {

namespace {

Observation observation(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array() || j.size() != kObsDim)
    throw Error(where + ": expected an observation of " + std::to_string(kObsDim) + " numbers");
  Observation o;
  for (uint32_t i = 0; i < kObsDim; ++i) {
    if (!j[i].is_number()) throw Error(where + "[" + std::to_string(i) + "]: not a number");
    o[i] = j[i].get<float>();
    if (!std::isfinite(o[i])) throw Error(where + "[" + std::to_string(i) + "]: not finite");
  }
  return o;
}

const nlohmann::json& nonempty_list(const nlohmann::json& j, const char* key, const std::string& origin) {
  if (!j.is_object() || !j.contains(key)) throw Error(origin + ": missing \"" + key + "\"");
  const nlohmann::json& v = j.at(key);
  if (!v.is_array() || v.empty()) throw Error(origin + ": \"" + key + "\" must be a non-empty list");
  return v;
}

}  // namespace

Problem problem_from_json(const nlohmann::json& j, const std::string& origin) {
  Problem p;
  const auto& tracks = nonempty_list(j, "tracks", origin);
  const auto& dets = nonempty_list(j, "detections", origin);
  for (size_t t = 0; t < tracks.size(); ++t) {
    const std::string where = origin + ": tracks[" + std::to_string(t) + "]";
    if (!tracks[t].is_array() || tracks[t].empty()) throw Error(where + ": expected a non-empty list of observations");
    Track track;
    for (size_t r = 0; r < tracks[t].size(); ++r)
      track.push_back(observation(tracks[t][r], where + "[" + std::to_string(r) + "]"));
    p.tracks.push_back(std::move(track));
  }
  for (size_t d = 0; d < dets.size(); ++d)
    p.detections.push_back(observation(dets[d], origin + ": detections[" + std::to_string(d) + "]"));
  return p;
}

Problem read_problem(const std::string& path) { return problem_from_json(io::parse_json_file(path), path); }

nlohmann::json result_to_json(const LogAssignment& z, const std::vector<int>& matches) {
  nlohmann::json rows = nlohmann::json::array();
  for (uint32_t i = 0; i <= z.m; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (uint32_t j = 0; j <= z.n; ++j) row.push_back(z.at(i, j));
    rows.push_back(std::move(row));
  }
  return {{"log_assignment", std::move(rows)}, {"matches", matches}};
}

}  // namespace odam::associator
