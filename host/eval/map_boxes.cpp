#include "host/eval/map_boxes.h"

namespace odam::eval {

std::vector<Prediction> predictions(std::span<const backend::MappedObject> objects, const std::string& scene) {
  std::vector<Prediction> out;
  for (const auto& o : objects)
    out.push_back(
        {scene, o.class_id < uint32_t(kNumClasses) ? int(o.class_id) : -1, o.fit.box, o.score < 0 ? 0.0 : o.score});
  return out;
}

std::vector<Evaluation> score_boxes(std::span<const Prediction> pred, std::span<const GroundTruth> gt,
                                    Protocol protocol) {
  std::vector<Evaluation> out;
  for (double t : kThresholds) out.push_back(evaluate(pred, gt, t, protocol));
  return out;
}

}  // namespace odam::eval
