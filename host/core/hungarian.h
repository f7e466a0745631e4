#pragma once
// Exact minimum-cost assignment (the Hungarian method with Jonker-Volgenant style potentials and
// shortest augmenting paths, O(min^2 max)) for any rows x cols matrix.
#include <cstddef>
#include <span>
#include <vector>

namespace odam {

// cost: row-major rows x cols, every entry finite. Returns, for each row, its column or -1:
// exactly min(rows, cols) rows get distinct columns, with the smallest total cost.
std::vector<int> hungarian(std::span<const double> cost, size_t rows, size_t cols);

}  // namespace odam
