#include "host/detector/recorder.h"
#include "runtime/ops/attention.h"
#include "runtime/ops/eltwise.h"
#include "runtime/ops/norm.h"

namespace odam::detector {

rt::Tensor& Recorder::decoder(const Decoder& w, const rt::Tensor& memory, const rt::Tensor& pos, uint32_t tokens) {
  const uint32_t d = arch.d_model, q = arch.queries, layers = arch.decoder_layers;
  const int64_t t = tokens;
  // Every layer's cross-attention K (of memory + pos) and V (of memory), two gemms in all.
  rt::Tensor& memory_pos = pool.acquire({t, d}, "dec.memory+pos");
  rt::ops::eltwise(stream, rt::ops::EltOp::Add, memory, &pos, memory_pos, "dec.memory+pos");
  rt::Tensor& k = pool.acquire({t, layers * d}, "dec.memory_k");
  rt::Tensor& v = pool.acquire({t, layers * d}, "dec.memory_v");
  linear(memory_pos, w.memory_k, k, tokens, nullptr, false, "dec.memory_k_proj(all layers)");
  linear(memory, w.memory_v, v, tokens, nullptr, false, "dec.memory_v_proj(all layers)");
  pool.release(memory_pos);

  rt::Tensor& tgt = pool.acquire({q, d}, "dec.tgt");
  rt::Tensor& qkv = pool.acquire({q, 3 * d}, "dec.qkv");
  rt::Tensor& cross_q = pool.acquire({q, d}, "dec.cross_q");
  rt::Tensor& attn = pool.acquire({q, d}, "dec.attn");
  rt::Tensor& ff = pool.acquire({q, arch.ffn}, "dec.ffn");
  const rt::ops::AttentionShape self_shape{1, q, q, arch.heads, arch.head_dim()};
  const rt::ops::AttentionShape cross_shape{1, q, tokens, arch.heads, arch.head_dim()};
  auto norm = [&](const nn::Norm& n, rt::Tensor& x, const std::string& name) {
    rt::ops::layernorm(stream, x, nullptr, n.gamma, n.beta, x, q, d, 1e-5f, name);
  };
  for (uint32_t l = 0; l < layers; ++l) {
    const DecoderLayer& dl = w.layers[l];
    const std::string p = "dec." + std::to_string(l) + ".";
    // The first layer's self-attention block and cross-attention queries are constants.
    const rt::Tensor* queries = &w.first_cross_q;
    const rt::Tensor* residual = &w.first_tgt;
    if (l > 0) {
      linear(tgt, dl.self_qkv, qkv, q, &dl.self_residual, false, p + "self_attn.qkv_proj");
      rt::ops::attention(stream, {&qkv, 0, 3 * d}, {&qkv, d, 3 * d}, {&qkv, 2 * d, 3 * d}, nullptr, attn, self_shape,
                         p + "self_attn");
      linear(attn, dl.self_out, tgt, q, &tgt, false, p + "self_attn.out_proj+residual");
      norm(dl.norm1, tgt, p + "norm1");
      linear(tgt, dl.cross_q, cross_q, q, &dl.cross_q_residual, false, p + "cross_attn.q_proj");
      queries = &cross_q;
      residual = &tgt;
    }
    rt::ops::attention(stream, {queries}, {&k, l * d, layers * d}, {&v, l * d, layers * d}, nullptr, attn, cross_shape,
                       p + "cross_attn");
    linear(attn, dl.cross_out, tgt, q, residual, false, p + "cross_attn.out_proj+residual");
    norm(dl.norm2, tgt, p + "norm2");
    linear(tgt, dl.linear1, ff, q, nullptr, true, p + "linear1+relu");
    linear(ff, dl.linear2, tgt, q, &tgt, false, p + "linear2+residual");
    norm(dl.norm3, tgt, p + "norm3");
  }
  norm(w.norm, tgt, "dec.norm");
  for (const rt::Tensor* s : {&k, &v, &qkv, &cross_q, &attn, &ff}) pool.release(*s);
  return tgt;
}

}  // namespace odam::detector
