#pragma once
// The evaluation table of `odam eval` and `odam run`, laid out like the paper's Table 1 turned
// on its side: a row per evaluation class and the pooled average row, precision, recall and F1
// as percentages with one decimal, then the counts.
#include <string>

#include "host/eval/protocol.h"

namespace odam::eval {

std::string format_table(const Evaluation& e, Protocol protocol);

}  // namespace odam::eval
