#include "host/eval/table.h"

#include <cstdio>

namespace odam::eval {
namespace {

std::string row(const char* name, const Counts& c) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%-10s %6.1f %6.1f %6.1f %6d %6d %6d\n", name, 100 * c.precision(), 100 * c.recall(),
                100 * c.f1(), c.tp, c.n_pred, c.n_gt);
  return buf;
}

}  // namespace

std::string format_table(const Evaluation& e, Protocol protocol) {
  std::string out = "IoU > " + threshold_name(e.threshold) + " (" + protocol_name(protocol) + " protocol)\n";
  char header[128];
  std::snprintf(header, sizeof header, "%-10s %6s %6s %6s %6s %6s %6s\n", "class", "P%", "R%", "F1%", "TP", "pred",
                "GT");
  out += header;
  for (int c = 0; c < kNumClasses; ++c) out += row(std::string(kClassNames[c]).c_str(), e.classes[c]);
  out += row("average", e.average);
  const FalsePositives& f = e.false_positives;
  char fp[192];
  std::snprintf(fp, sizeof fp,
                "predictions that took no box: %d (%d duplicates, %d mislocated, %d of another class, %d on nothing)\n",
                f.total(), f.duplicate, f.mislocated, f.wrong_class, f.on_nothing);
  out += fp;
  return out;
}

}  // namespace odam::eval
