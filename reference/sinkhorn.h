#pragma once
// CPU reference, in double precision, for the log-domain Sinkhorn with dustbin.
#include <cstdint>
#include <vector>

namespace odam::ref {

// SuperGlue's log_optimal_transport on scores [batch, m, n] with one dustbin score; returns the
// log assignment [batch, m + 1, n + 1] after `iters` iterations.
std::vector<double> log_sinkhorn(const std::vector<float>& scores, float bin_score, uint32_t batch, uint32_t m,
                                 uint32_t n, uint32_t iters);

}  // namespace odam::ref
