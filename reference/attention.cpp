#include "reference/attention.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace odam::ref {

namespace {

int channel(const AttnShape& s, int h, int d) { return s.interleaved ? d * s.heads + h : h * s.head_dim + d; }

// Rows [b * len, (b + 1) * len) of head h as a len x head_dim matrix.
Eigen::MatrixXd head_rows(const AttnOperand& in, const AttnShape& s, int b, int len, int h) {
  const int stride = in.row_stride ? in.row_stride : s.heads * s.head_dim;
  Eigen::MatrixXd m(len, s.head_dim);
  for (int i = 0; i < len; ++i)
    for (int d = 0; d < s.head_dim; ++d)
      m(i, d) = (*in.values)[size_t(b * len + i) * stride + in.col_offset + channel(s, h, d)];
  return m;
}

}  // namespace

std::vector<double> attention(const AttnOperand& q, const AttnOperand& k, const AttnOperand& v,
                              const std::vector<float>& mask, const AttnShape& s) {
  const int channels = s.heads * s.head_dim;
  const double scale = s.scale != 0 ? s.scale : 1.0 / std::sqrt(double(s.head_dim));
  std::vector<double> out(size_t(s.batch) * s.q_len * channels, 0.0);
  for (int b = 0; b < s.batch; ++b)
    for (int h = 0; h < s.heads; ++h) {
      const Eigen::MatrixXd qh = head_rows(q, s, b, s.q_len, h), kh = head_rows(k, s, b, s.kv_len, h),
                            vh = head_rows(v, s, b, s.kv_len, h);
      Eigen::MatrixXd p = scale * qh * kh.transpose();  // q_len x kv_len
      for (int i = 0; i < s.q_len; ++i) {
        double mx = -INFINITY;
        for (int j = 0; j < s.kv_len; ++j)
          if (mask.empty() || mask[size_t(b) * s.kv_len + j] == 0.0f) mx = std::max(mx, p(i, j));
        double sum = 0;
        for (int j = 0; j < s.kv_len; ++j) {
          const bool keep = mask.empty() || mask[size_t(b) * s.kv_len + j] == 0.0f;
          p(i, j) = keep ? std::exp(p(i, j) - mx) : 0.0;
          sum += p(i, j);
        }
        if (sum > 0) p.row(i) /= sum;  // sum 0: every key masked, the row stays zero
      }
      const Eigen::MatrixXd o = p * vh;
      for (int i = 0; i < s.q_len; ++i)
        for (int d = 0; d < s.head_dim; ++d) out[size_t(b * s.q_len + i) * channels + channel(s, h, d)] = o(i, d);
    }
  return out;
}

}  // namespace odam::ref
