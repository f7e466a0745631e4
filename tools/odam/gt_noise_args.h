#pragma once
// --gt-noise C,Y,S and --gt-seed N (odam eval, odam batch --merge): the ground truth scored
// against is perturbed as annotations are (host/eval/annotation_noise.h).
#include <string>

#include "host/eval/annotation_noise.h"
#include "tools/odam/cli.h"

namespace odam::cli {

inline constexpr const char* kGtNoiseHelp =
    "  --gt-noise C,Y,S     score against ground truth with annotation error: sigmas of each centre coordinate\n"
    "                       (m), the yaw (degrees) and each size (relative), e.g. 0.075,5,0.05 as Scan2CAD's\n"
    "  --gt-seed N          the seed of that error (default 0)\n";

// Zero noise unless --gt-noise is given; throws std::invalid_argument on anything but three
// numbers >= 0 (the centre at most 10 m, the yaw at most 180 degrees, the size at most 1).
eval::AnnotationNoise gt_noise(const Args& a);

}  // namespace odam::cli
