#pragma once
// Pooling over NHWC maps and over rows: 2D max-pool (ResNet's stem) and the mean over the rows
// of [batch, rows, cols] (ODAM's average pool of a track's history). Portable tier also in fp16
// storage.
#include <cstdint>
#include <string>

#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::rt::ops {

struct Pool2dShape {
  uint32_t batch = 1, height = 0, width = 0, channels = 0, kernel = 3, stride = 2, pad = 1;
  // Floor of (size + 2 pad - kernel) / stride, plus one; 0 when the window does not fit.
  uint32_t out_height() const;
  uint32_t out_width() const;
};

// NHWC in [batch, height, width, channels], out [batch, out_height, out_width, channels].
// PyTorch nn.MaxPool2d semantics: padded positions never win, output size floored (no
// ceil_mode), pad at most kernel / 2 so that every window holds a real value.
void maxpool2d(Stream& s, const Tensor& in, Tensor& out, const Pool2dShape& shape, const std::string& name = "maxpool");

// out[b, c] = mean over r of in[b, r, c]; in [batch, rows, cols], out [batch, cols].
void mean_rows(Stream& s, const Tensor& in, Tensor& out, uint32_t batch, uint32_t rows, uint32_t cols,
               const std::string& name = "meanpool");

// out[b, c] = scale * sum over the rows r of sequence b of weights[r] * in[r, c]; in [rows, cols],
// segments [batch, 2] (first row, rows; floats holding whole numbers), weights [rows], out
// [batch, cols]. fp32 storage.
void segment_mean(Stream& s, const Tensor& in, const Tensor& segments, const Tensor& weights, Tensor& out,
                  uint32_t batch, uint32_t rows, uint32_t cols, float scale, const std::string& name = "segment_mean");

}  // namespace odam::rt::ops
