#include "host/pipeline/run_sequence.h"

#include <optional>
#include <string>

#include "host/core/error.h"
#include "host/detector/preprocess.h"
#include "host/eval/association.h"
#include "host/io/image.h"

namespace odam::pipeline {

DetectionSource detector_source(const io::Sequence& sequence, const DetectorRun& run, RunProfile* profile) {
  return [&sequence, run, profile](size_t k) {
    detector::Detector& detector = *run.detector;
    io::FrameDetections out;
    out.frame = sequence.frames()[k].id;
    std::optional<RunProfile::Scope> scope;
    if (profile) scope.emplace(*profile, "detector");
    const io::RgbImage image = sequence.load_rgb(k);
    const detector::NetworkInput input = detector::preprocess(image, run.short_side, run.max_size);
    const detector::RawOutputs raw = detector.run(input.nhwc, input.height, input.width);
    out.detections = detector::postprocess(raw, image.width, image.height, sequence.k(), run.postprocess);
    out.instances.assign(out.detections.size(), kNoInstance);
    if (profile && detector.stream()) profile->add_layers("detector", detector.stream()->timings());
    return out;
  };
}

DetectionSource file_source(const io::Sequence& sequence, const io::DetectionsFile& file, const std::string& name) {
  if (file.width != sequence.width() || file.height != sequence.height())
    throw Error(name + ": boxes are for " + std::to_string(file.width) + "x" + std::to_string(file.height) +
                " images, the sequence's frames are " + std::to_string(sequence.width()) + "x" +
                std::to_string(sequence.height()));
  if (!file.has_3d && !file.frames.empty())
    throw Error(name + ": detections without center/size/yaw; odam run needs the 3D attributes to place objects");
  return [&sequence, &file](size_t k) {
    const uint32_t id = sequence.frames()[k].id;
    if (const io::FrameDetections* f = file.find(id)) return *f;
    return io::FrameDetections{id, {}, {}};
  };
}

SequenceRun run_sequence(const io::Sequence& sequence, const DetectionSource& source, SequenceMapper& mapper,
                         Progress* progress) {
  SequenceRun run;
  run.detections.width = sequence.width();
  run.detections.height = sequence.height();
  run.detections.has_3d = true;
  for (size_t k = 0; k < sequence.size(); ++k) {
    io::FrameDetections f = source(k);
    mapper.add_frame(f.frame, sequence.frames()[k].t_wc, f.detections, f.instances);
    for (int i : f.instances) run.detections.has_instances = run.detections.has_instances || i != kNoInstance;
    run.detections.frames.push_back(std::move(f));
    if (progress) progress->step(std::to_string(mapper.tracks()) + " tracks");
  }
  if (progress) progress->finish();
  run.map = mapper.finish();
  return run;
}

}  // namespace odam::pipeline
