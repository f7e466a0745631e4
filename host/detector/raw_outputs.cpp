#include "host/detector/raw_outputs.h"

#include <charconv>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "host/core/error.h"

namespace odam::detector {

double json_number(float v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof(buf) - 1, v).ptr;
  *end = 0;
  return std::strtod(buf, nullptr);
}

namespace {
template <class M, class R>
std::array<std::pair<const char*, M*>, 6> named_of(R& r) {
  return {{{"pred_logits", &r.logits},
           {"pred_boxes", &r.boxes},
           {"pred_angle", &r.angle},
           {"pred_offset", &r.offset},
           {"pred_size", &r.size},
           {"pred_depth", &r.depth}}};
}
}  // namespace

std::array<std::pair<const char*, const Matrix*>, 6> RawOutputs::named() const { return named_of<const Matrix>(*this); }
std::array<std::pair<const char*, Matrix*>, 6> RawOutputs::named() { return named_of<Matrix>(*this); }

nlohmann::json raw_to_json(const RawOutputs& raw) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, m] : raw.named()) {
    nlohmann::json rows = nlohmann::json::array();
    for (uint32_t r = 0; r < m->rows; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (uint32_t c = 0; c < m->cols; ++c) row.push_back(json_number(m->at(r, c)));
      rows.push_back(std::move(row));
    }
    j[key] = std::move(rows);
  }
  return j;
}

RawOutputs raw_from_json(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object()) throw Error(file + ": expected a JSON object with the keys pred_logits, pred_boxes, ...");
  RawOutputs raw;
  for (auto& [key, m] : raw.named()) {
    const auto bad = [&, k = key](const std::string& what) { return Error(file + ": key '" + k + "' " + what); };
    if (!j.contains(key)) throw bad("is missing");
    const auto& rows = j.at(key);
    if (!rows.is_array() || rows.empty() || !rows[0].is_array()) throw bad("is not a non-empty list of lists");
    m->rows = uint32_t(rows.size());
    m->cols = uint32_t(rows[0].size());
    for (const auto& row : rows) {
      if (!row.is_array() || row.size() != m->cols) throw bad("has rows of different lengths");
      for (const auto& v : row) {
        if (!v.is_number()) throw bad("holds a value that is not a number");
        m->values.push_back(v.get<float>());
      }
    }
  }
  return raw;
}

}  // namespace odam::detector
