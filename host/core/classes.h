#pragma once
// The 8 evaluation classes of the Scan2CAD benchmark (docs/released-code.md, "Classes"): the
// detector's first 8 class ids. Predictions and ground truth of any other class are not scored.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace odam {

inline constexpr int kNumClasses = 8;
inline constexpr std::array<std::string_view, kNumClasses> kClassNames = {"display", "table", "bathtub", "trashbin",
                                                                          "sofa",    "chair", "cabinet", "bookshelf"};

// The class id of an evaluation class name, or -1 for any other name.
inline int class_id_of(std::string_view name) {
  for (int i = 0; i < kNumClasses; ++i)
    if (kClassNames[i] == name) return i;
  return -1;
}

// An evaluation class's name, or "class_<id>" for the others.
inline std::string class_name(uint32_t class_id) {
  return class_id < kClassNames.size() ? std::string(kClassNames[class_id]) : "class_" + std::to_string(class_id);
}

}  // namespace odam
