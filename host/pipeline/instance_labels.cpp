#include "host/pipeline/instance_labels.h"

#include <algorithm>
#include <numeric>

#include "host/core/box_iou.h"
#include "host/eval/association.h"

namespace odam::pipeline {

void label_instances(io::DetectionsFile& detections, const io::DetectionsFile& oracle, double min_iou) {
  for (io::FrameDetections& f : detections.frames) {
    f.instances.assign(f.detections.size(), kNoInstance);
    const io::FrameDetections* truth = oracle.find(f.frame);
    if (!truth) continue;
    std::vector<size_t> order(f.detections.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return f.detections[a].score > f.detections[b].score; });
    std::vector<bool> taken(truth->detections.size(), false);
    for (size_t d : order) {
      double best = min_iou;
      int pick = -1;
      for (size_t t = 0; t < truth->detections.size(); ++t) {
        if (taken[t] || truth->instances[t] == kNoInstance) continue;
        const double iou = odam::iou_2d(f.detections[d].box, truth->detections[t].box);
        if (iou >= best) best = iou, pick = int(t);
      }
      if (pick < 0) continue;
      taken[size_t(pick)] = true;
      f.instances[d] = truth->instances[size_t(pick)];
    }
  }
  detections.has_instances = true;
}

}  // namespace odam::pipeline
