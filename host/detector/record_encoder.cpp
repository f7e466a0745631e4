#include "host/detector/recorder.h"
#include "runtime/ops/attention.h"
#include "runtime/ops/eltwise.h"
#include "runtime/ops/norm.h"

namespace odam::detector {

void Recorder::encoder(const std::vector<EncoderLayer>& w, rt::Tensor& src, const rt::Tensor& pos, uint32_t tokens) {
  const uint32_t d = arch.d_model;
  const int64_t t = tokens;
  rt::Tensor& qk_in = pool.acquire({t, d}, "enc.src+pos");
  rt::Tensor& qk = pool.acquire({t, 2 * d}, "enc.qk");
  rt::Tensor& v = pool.acquire({t, d}, "enc.v");
  rt::Tensor& attn = pool.acquire({t, d}, "enc.attn");
  rt::Tensor& ff = pool.acquire({t, arch.ffn}, "enc.ffn");
  const rt::ops::AttentionShape shape{1, tokens, tokens, arch.heads, arch.head_dim()};
  for (size_t l = 0; l < w.size(); ++l) {
    const EncoderLayer& e = w[l];
    const std::string p = "enc." + std::to_string(l) + ".";
    rt::ops::eltwise(stream, rt::ops::EltOp::Add, src, &pos, qk_in, p + "q=k=src+pos");
    linear(qk_in, e.qk, qk, tokens, nullptr, false, p + "qk_proj");
    linear(src, e.v, v, tokens, nullptr, false, p + "v_proj");
    rt::ops::attention(stream, {&qk, 0, 2 * d}, {&qk, d, 2 * d}, {&v}, nullptr, attn, shape, p + "attention");
    linear(attn, e.out, src, tokens, &src, false, p + "out_proj+residual");
    rt::ops::layernorm(stream, src, nullptr, e.norm1.gamma, e.norm1.beta, src, tokens, d, 1e-5f, p + "norm1");
    linear(src, e.linear1, ff, tokens, nullptr, true, p + "linear1+relu");
    linear(ff, e.linear2, src, tokens, &src, false, p + "linear2+residual");
    rt::ops::layernorm(stream, src, nullptr, e.norm2.gamma, e.norm2.beta, src, tokens, d, 1e-5f, p + "norm2");
  }
  for (const rt::Tensor* s : {&qk_in, &qk, &v, &attn, &ff}) pool.release(*s);
}

}  // namespace odam::detector
