#pragma once
// Ground-truth instances for a detector's detections, so that the association accuracy can be
// measured on them as well: in each frame, detections (by descending score) take the oracle
// detection (host/oracle/oracle.h) of the same frame whose box overlaps theirs most, when that
// 2D IoU is at least min_iou; the rest are detections of nothing.
#include "host/io/detections_file.h"

namespace odam::pipeline {

void label_instances(io::DetectionsFile& detections, const io::DetectionsFile& oracle, double min_iou = 0.5);

}  // namespace odam::pipeline
