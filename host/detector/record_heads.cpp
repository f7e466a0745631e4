#include "host/detector/recorder.h"
#include "runtime/ops/eltwise.h"
#include "runtime/ops/gemm.h"

namespace odam::detector {

HeadOutputs Recorder::heads(const Heads& w, const rt::Tensor& hs) {
  const uint32_t q = arch.queries, h = arch.mlp_hidden, n = uint32_t(kMlpHeads.size());
  HeadOutputs out;
  out.logits = &pool.acquire({q, arch.classes + 1}, "pred_logits");
  linear(hs, w.cls, *out.logits, q, nullptr, false, "heads.class_embed");
  rt::Tensor& h1 = pool.acquire({q, n * h}, "heads.hidden1");
  linear(hs, w.hidden1, h1, q, nullptr, true, "heads.mlp.layer0(all)+relu");
  // The five second layers as one batched gemm over h-column blocks of h1 and h2, their biases
  // coming in through the residual.
  rt::Tensor& h2 = pool.acquire({q, n * h}, "heads.hidden2");
  rt::ops::GemmShape g;
  g.M = q, g.N = h, g.K = h, g.batch = n, g.b_layout = layout;
  g.lda = g.ldc = n * h;
  g.stride_a = g.stride_c = h;
  g.stride_b = int64_t(w.hidden2_weight.numel() / n);
  rt::ops::gemm(stream, h1, w.hidden2_weight, h2, g, {nullptr, &w.hidden2_residual, true},
                "heads.mlp.layer1(all)+relu");
  out.boxes = &pool.acquire({q, 4}, "pred_boxes");
  rt::ops::GemmShape box;
  box.M = q, box.N = 4, box.K = h, box.b_layout = layout, box.lda = n * h;
  rt::ops::gemm(stream, h2, w.box.weight, *out.boxes, box, {&w.box.bias}, "heads.bbox.layer2");
  rt::ops::eltwise(stream, rt::ops::EltOp::Sigmoid, *out.boxes, nullptr, *out.boxes, "heads.bbox.sigmoid");
  out.rest = &pool.acquire({q, w.rest_width}, "pred_rest");
  linear(h2, w.rest, *out.rest, q, nullptr, false, "heads.offset|angle|size|depth.layer2");
  pool.release(h1);
  pool.release(h2);
  return out;
}

}  // namespace odam::detector
