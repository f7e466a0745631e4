#pragma once
// Log-domain Sinkhorn with a dustbin row and column, as SuperGlue's log_optimal_transport that
// ODAM's associator runs on its match scores. fp32 only.
#include <cstdint>
#include <string>

#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::rt::ops {

// Largest m or n. Each pass loops over at most 1024 rows or columns, well inside llvmpipe's
// 65535 loop iterations per invocation (docs/kernels.md).
constexpr uint32_t kSinkhornMaxSide = 1023;

// scores [batch, m, n]; bin_score 1 element (the learned dustbin score); out [batch, m + 1, n + 1]
// = the log assignment. Z = [[scores, bin], [bin, bin]]; norm = -log(m + n);
// log_mu = [norm] * m ++ [log(n) + norm], log_nu = [norm] * n ++ [log(m) + norm]; u = v = 0, then
// `iters` times u = log_mu - logsumexp_j(Z + v), v = log_nu - logsumexp_i(Z + u); out = Z + u_i +
// v_j - norm. Needs 1 <= m, n <= kSinkhornMaxSide. potentials [batch, m + 1 + n + 1] is
// scratch for u and v. Records 2 * iters + 2 dispatches: every half-iteration depends on the
// whole previous one, and a dispatch boundary is the one barrier that spans workgroups.
void log_sinkhorn(Stream& s, const Tensor& scores, const Tensor& bin_score, Tensor& potentials, Tensor& out,
                  uint32_t batch, uint32_t m, uint32_t n, uint32_t iters = 100, const std::string& name = "sinkhorn");

}  // namespace odam::rt::ops
