#pragma once
// Fused multi-head attention (scores, key-padding mask, softmax and the V product in one
// dispatch, online softmax: nothing of size q_len x kv_len is written). fp32 storage.
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::rt::ops {

enum class HeadLayout {
  Contiguous,   // channel c = h * head_dim + d (DETR, nn.MultiheadAttention)
  Interleaved,  // channel c = d * heads + h (ODAM/SuperGlue GNN: view(dim, heads))
};

// A q, k or v operand: rows of `row_stride` floats, the heads * head_dim channels starting at
// column `col_offset`, so q/k/v may be column blocks of one projection output ([tokens, 768]
// with q at 0, k at 256, v at 512, stride 768). row_stride 0 means heads * head_dim.
struct AttnInput {
  const Tensor* tensor;
  uint32_t col_offset = 0;
  uint32_t row_stride = 0;
};

struct AttentionShape {
  uint32_t batch = 1, q_len = 0, kv_len = 0, heads = 0, head_dim = 0;
  HeadLayout layout = HeadLayout::Contiguous;
  float scale = 0;  // 0: 1 / sqrt(head_dim)
};

// out[b, i, :] (dense [batch, q_len, heads * head_dim], channels in `layout`) = per head
// softmax(scale * q k^T + mask) v. Batch strides are q_len (kv_len) rows. key_padding_mask:
// optional [batch, kv_len]; non-zero ignores that key; a query whose keys are all masked gets
// zeros. head_dim up to 128.
void attention(Stream& s, AttnInput q, AttnInput k, AttnInput v, const Tensor* key_padding_mask, Tensor& out,
               const AttentionShape& shape, const std::string& name = "attention");

// Self-attention over packed sequences of different lengths, all in one dispatch (ODAM's fuser
// over the tracks' windows with their identical padding rows folded into one). The table lists
// blocks of at most kSegmentQueries queries (segment_query_blocks): item b is the sequence of rows
// blocks[3b] .. blocks[3b] + blocks[3b + 1] - 1 of q, k, v and out and its queries from row
// blocks[3b + 2] of it on (floats holding whole numbers; an item of 0 rows does nothing). The
// queries attend over their sequence's rows, each key counting key_weights[row] times (a float
// > 0). q, k, v and out have `rows` rows; out rows that belong to no sequence are not written.
// shape.batch is the number of items; its q_len and kv_len are unused.
constexpr uint32_t kSegmentQueries = 32;
struct AttentionSegments {
  const Tensor* blocks = nullptr;       // [batch, 3]
  const Tensor* key_weights = nullptr;  // [rows]
  uint32_t rows = 0;
};
// The table for sequences given as (first row, rows) pairs, padded with empty items to `items`
// (at least the blocks needed: at most sequences + rows / kSegmentQueries).
std::vector<float> segment_query_blocks(const std::vector<float>& sequences, size_t items);
void segmented_attention(Stream& s, AttnInput q, AttnInput k, AttnInput v, const AttentionSegments& segments,
                         Tensor& out, const AttentionShape& shape, const std::string& name = "attention");

}  // namespace odam::rt::ops
