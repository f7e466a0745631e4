#pragma once
// CPU reference, in double precision, for fused multi-head attention.
#include <cstdint>
#include <vector>

namespace odam::ref {

struct AttnShape {
  int batch = 1, q_len = 0, kv_len = 0, heads = 0, head_dim = 0;
  bool interleaved = false;  // channel d * heads + h, else h * head_dim + d
  double scale = 0;          // 0: 1 / sqrt(head_dim)
};

// Rows of row_stride values (0: heads * head_dim); the channels start at col_offset.
struct AttnOperand {
  const std::vector<float>* values;
  int col_offset = 0, row_stride = 0;
};

// Dense [batch, q_len, heads * head_dim]: per head softmax(scale q k^T, masked keys left out) v;
// a query with every key masked gets zeros. mask: empty, or [batch, kv_len] with non-zero = masked.
std::vector<double> attention(const AttnOperand& q, const AttnOperand& k, const AttnOperand& v,
                              const std::vector<float>& mask, const AttnShape& shape);

}  // namespace odam::ref
