#pragma once
// The sequence options every verb that reads a sequence shares (--stride, --max-frames), and the
// one-line summary it prints of what it read.
#include <string>

#include "host/io/sequence.h"
#include "tools/odam/cli.h"

namespace odam::cli {

inline constexpr const char* kSequenceOptionsHelp =
    "  --stride N        keep every N-th frame (default 1), counted after frames with inf/NaN poses are skipped\n"
    "  --max-frames N    then keep at most N frames (default 0: all)\n";

// Throws std::invalid_argument on a stride below 1 or a negative frame count.
io::SequenceOptions sequence_options(const Args& a);

// "scene0011_00: 300 of 302 frames (2 skipped: inf/NaN pose), 1296x968, axis alignment from
// scene0011_00.txt"; for an ARKitScenes capture also the frames without a trajectory sample and,
// when it is the ground truth, a summary of its annotation (reading it).
std::string describe(const io::Sequence& sequence);

}  // namespace odam::cli
