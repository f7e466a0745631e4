#pragma once
// One pass over a sequence: each frame's detections (from the detector on the device or from a
// detections file) go to the mapper; the detections are kept, so that a run can be repeated
// from them (odam run --detections, odam ablate) without the detector.
#include <functional>

#include "host/detector/detector.h"
#include "host/io/detections_file.h"
#include "host/io/sequence.h"
#include "host/pipeline/progress.h"
#include "host/pipeline/run_profile.h"
#include "host/pipeline/sequence_mapper.h"

namespace odam::pipeline {

// Frame k of the sequence (its index among the selected frames) -> its detections.
using DetectionSource = std::function<io::FrameDetections(size_t k)>;

// The detector on each frame, resized to short_side / max_size (detector/preprocess.h), then
// post-processed in the frame's pixels with the sequence's K. `profile` may be null.
struct DetectorRun {
  detector::Detector* detector = nullptr;
  uint32_t short_side = 800, max_size = 1333;
  detector::PostprocessOptions postprocess;
};
DetectionSource detector_source(const io::Sequence& sequence, const DetectorRun& run, RunProfile* profile);

// A detections file's frames. Throws Error naming the file when its image size differs from
// the sequence's or its detections carry no 3D attributes (the map needs them).
DetectionSource file_source(const io::Sequence& sequence, const io::DetectionsFile& file, const std::string& name);

struct SequenceRun {
  MapResult map;
  io::DetectionsFile detections;  // what the source gave, frame by frame
};

// `progress` may be null.
SequenceRun run_sequence(const io::Sequence& sequence, const DetectionSource& source, SequenceMapper& mapper,
                         Progress* progress);

}  // namespace odam::pipeline
