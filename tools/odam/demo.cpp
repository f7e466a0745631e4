// odam demo: a miniature DETR front end (ResNet-style stem, input projection, sine positions,
// one post-norm transformer encoder layer, a class head) on a synthetic image, recorded into
// one stream, run on the device and checked against the double-precision CPU reference that
// the kernel tests use. It is the main job until the full pipeline lands.
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "reference/attention.h"
#include "reference/eltwise.h"
#include "reference/matmul.h"
#include "reference/norm.h"
#include "reference/pool.h"
#include "reference/posenc.h"
#include "runtime/device.h"
#include "runtime/ops/attention.h"
#include "runtime/ops/conv2d.h"
#include "runtime/ops/eltwise.h"
#include "runtime/ops/gemm.h"
#include "runtime/ops/norm.h"
#include "runtime/ops/pool.h"
#include "runtime/ops/posenc.h"
#include "runtime/stream.h"
#include "tools/odam/cli.h"

namespace odam::cli {

namespace {

constexpr uint32_t kH = 64, kW = 96, kStem = 16, kMid = 32, kD = 64, kHeads = 4, kFfn = 128, kClasses = 8;
constexpr uint32_t kTokH = kH / 8, kTokW = kW / 8, kTokens = kTokH * kTokW;
constexpr double kTolerance = 1e-4;  // relative to the output's magnitude, after ~20 fp32 ops

using Values = std::vector<float>;

Values uniform(size_t n, std::mt19937& rng, float lo, float hi) {
  std::uniform_real_distribution<float> u(lo, hi);
  Values v(n);
  for (auto& x : v) x = u(rng);
  return v;
}
Values weights(size_t out, size_t in, std::mt19937& rng) {
  const float s = 1.0f / std::sqrt(float(in));
  return uniform(out * in, rng, -s, s);
}
Values to_float(const std::vector<double>& v) { return Values(v.begin(), v.end()); }

// A synthetic RGB picture (gradients and a bright square), NHWC with a zero 4th channel.
Values synthetic_image() {
  Values img(kH * kW * 4, 0.0f);
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      float* p = &img[(y * kW + x) * 4];
      const bool square = y > 20 && y < 44 && x > 30 && x < 60;
      p[0] = float(x) / kW - 0.5f;
      p[1] = float(y) / kH - 0.5f;
      p[2] = square ? 1.5f : -0.4f;
    }
  return img;
}

struct Params {
  rt::ops::FoldedConv stem;
  Values mid_w, mid_b, proj_w, proj_b;
  Values wqk, bqk, wv, bv, wo, bo, ln1_g, ln1_b, w1, b1, w2, b2, ln2_g, ln2_b, wc, bc;
};

Params make_params() {
  std::mt19937 rng(2021);
  Params p;
  // The stem as a checkpoint has it: OIHW conv weights and batch-norm statistics, folded here.
  const Values stem_oihw = weights(kStem, 3 * 49, rng);
  const Values gamma = uniform(kStem, rng, 0.5f, 1.5f), beta = uniform(kStem, rng, -0.2f, 0.2f);
  const Values mean = uniform(kStem, rng, -0.1f, 0.1f), var = uniform(kStem, rng, 0.5f, 2.0f);
  const rt::ops::BatchNorm bn{gamma, beta, mean, var, 1e-5f};
  p.stem = rt::ops::fold_batchnorm(stem_oihw, kStem, 3, 7, 7, &bn, {}, 4);
  auto bias = [&](size_t n) { return uniform(n, rng, -0.1f, 0.1f); };
  p.mid_w = weights(kMid, 9 * kStem, rng), p.mid_b = bias(kMid);
  p.proj_w = weights(kD, kMid, rng), p.proj_b = bias(kD);
  p.wqk = weights(2 * kD, kD, rng), p.bqk = bias(2 * kD);
  p.wv = weights(kD, kD, rng), p.bv = bias(kD);
  p.wo = weights(kD, kD, rng), p.bo = bias(kD);
  p.ln1_g = uniform(kD, rng, 0.8f, 1.2f), p.ln1_b = bias(kD);
  p.w1 = weights(kFfn, kD, rng), p.b1 = bias(kFfn);
  p.w2 = weights(kD, kFfn, rng), p.b2 = bias(kD);
  p.ln2_g = uniform(kD, rng, 0.8f, 1.2f), p.ln2_b = bias(kD);
  p.wc = weights(kClasses, kD, rng), p.bc = bias(kClasses);
  return p;
}

// The same network on the CPU, stage by stage, rounding to fp32 between stages as the device
// stores its tensors.
Values reference(const Params& p, const Values& image) {
  ref::ConvProblem stem{1, kH, kW, 4, kStem, 7, 7, 2, 3, true};
  const Values x1 = to_float(ref::conv2d_nhwc(stem, image, p.stem.weight, p.stem.bias, {}));
  const Values x2 = to_float(ref::maxpool2d(x1, 1, kH / 2, kW / 2, kStem, 3, 2, 1));
  ref::ConvProblem mid{1, kH / 4, kW / 4, kStem, kMid, 3, 3, 2, 1, true};
  const Values x3 = to_float(ref::conv2d_nhwc(mid, x2, p.mid_w, p.mid_b, {}));
  ref::ConvProblem proj{1, kTokH, kTokW, kMid, kD, 1, 1, 1, 0, false};
  const Values src = to_float(ref::conv2d_nhwc(proj, x3, p.proj_w, p.proj_b, {}));
  const Values pos = to_float(ref::sine_position_2d(kTokH, kTokW, kTokH, kTokW, kD / 2, 10000.0, true, 2 * M_PI));
  const Values qk_in = to_float(ref::eltwise(ref::Elt::Add, src, pos));
  auto linear = [](const Values& x, const Values& w, const Values& b, uint32_t n, uint32_t k, bool relu,
                   const Values& res) {
    ref::GemmProblem g;
    g.M = kTokens, g.N = n, g.K = k, g.relu = relu;
    return to_float(ref::gemm(g, x, w, b, res));
  };
  const Values qk = linear(qk_in, p.wqk, p.bqk, 2 * kD, kD, false, {});
  const Values v = linear(src, p.wv, p.bv, kD, kD, false, {});
  ref::AttnShape as{1, int(kTokens), int(kTokens), int(kHeads), int(kD / kHeads)};
  const Values attn = to_float(ref::attention({&qk, 0, 2 * kD}, {&qk, kD, 2 * kD}, {&v, 0, 0}, {}, as));
  const Values s2 = linear(attn, p.wo, p.bo, kD, kD, false, src);
  const Values s3 = to_float(ref::layernorm(s2, {}, p.ln1_g, p.ln1_b, kTokens, kD, 1e-5));
  const Values ff = linear(s3, p.w1, p.b1, kFfn, kD, true, {});
  const Values s4 = linear(ff, p.w2, p.b2, kD, kFfn, false, s3);
  const Values s5 = to_float(ref::layernorm(s4, {}, p.ln2_g, p.ln2_b, kTokens, kD, 1e-5));
  const Values logits = linear(s5, p.wc, p.bc, kClasses, kD, false, {});
  return to_float(ref::softmax_rows(logits, kTokens, kClasses));
}

}  // namespace

int cmd_demo(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help", "profile"}, {"device", "repeat"});
  if (a.has("help")) {
    std::printf(
        "usage: odam demo [--device NAME|INDEX] [--profile] [--repeat N]\n"
        "Runs a miniature DETR front end (stem, input projection, sine positions, one encoder\n"
        "layer, class head) on a synthetic %ux%u image on the Vulkan device, recorded once and run\n"
        "N times (default 3), and checks the result against the CPU reference. --profile prints the\n"
        "GPU time of every dispatch.\n",
        kW, kH);
    return kExitOk;
  }
  const int repeat = a.get_int_in("repeat", 3, 1, kMaxRepeat);
  rt::DeviceOptions o;
  o.device = a.get("device");
  rt::Device dev(o);
  for (const auto& n : dev.notes()) std::fprintf(stderr, "odam demo: note: %s\n", n.c_str());

  const Params p = make_params();
  const Values image = synthetic_image();
  auto up = [&](const Values& v, std::vector<int64_t> shape, const char* name) {
    rt::Tensor t(dev, std::move(shape), rt::DType::F32, name);
    t.upload(v);
    return t;
  };
  auto buf = [&](std::vector<int64_t> shape, const char* name) {
    return rt::Tensor(dev, std::move(shape), rt::DType::F32, name);
  };
  auto img = up(image, {1, kH, kW, 4}, "image");
  auto stem_w = up(p.stem.weight, {kStem, 7, 7, 4}, "stem.w"), stem_b = up(p.stem.bias, {kStem}, "stem.b");
  auto mid_w = up(p.mid_w, {kMid, 3, 3, kStem}, "mid.w"), mid_b = up(p.mid_b, {kMid}, "mid.b");
  auto proj_w = up(p.proj_w, {kD, 1, 1, kMid}, "proj.w"), proj_b = up(p.proj_b, {kD}, "proj.b");
  auto wqk = up(p.wqk, {2 * kD, kD}, "wqk"), bqk = up(p.bqk, {2 * kD}, "bqk");
  auto wv = up(p.wv, {kD, kD}, "wv"), bv = up(p.bv, {kD}, "bv"), wo = up(p.wo, {kD, kD}, "wo"),
       bo = up(p.bo, {kD}, "bo");
  auto g1 = up(p.ln1_g, {kD}, "ln1.g"), be1 = up(p.ln1_b, {kD}, "ln1.b");
  auto w1 = up(p.w1, {kFfn, kD}, "w1"), b1 = up(p.b1, {kFfn}, "b1"), w2 = up(p.w2, {kD, kFfn}, "w2"),
       b2 = up(p.b2, {kD}, "b2");
  auto g2 = up(p.ln2_g, {kD}, "ln2.g"), be2 = up(p.ln2_b, {kD}, "ln2.b");
  auto wc = up(p.wc, {kClasses, kD}, "wc"), bc = up(p.bc, {kClasses}, "bc");
  auto x1 = buf({1, kH / 2, kW / 2, kStem}, "x1"), x2 = buf({1, kH / 4, kW / 4, kStem}, "x2");
  auto x3 = buf({1, kTokH, kTokW, kMid}, "x3"), src = buf({kTokens, kD}, "src"), pos = buf({kTokens, kD}, "pos");
  auto qk_in = buf({kTokens, kD}, "qk_in"), qk = buf({kTokens, 2 * kD}, "qk"), v = buf({kTokens, kD}, "v");
  auto attn = buf({kTokens, kD}, "attn"), s2 = buf({kTokens, kD}, "s2"), ff = buf({kTokens, kFfn}, "ff");
  auto s4 = buf({kTokens, kD}, "s4"), probs = buf({kTokens, kClasses}, "probs");

  rt::Stream s(dev, {true, rt::ShapeMode::Specialize});
  namespace ops = rt::ops;
  ops::conv2d(s, img, stem_w, x1, {1, kH, kW, 4, kStem, 7, 7, 2, 3}, {&stem_b, nullptr, true}, "stem.conv7x7+bn+relu");
  ops::maxpool2d(s, x1, x2, {1, kH / 2, kW / 2, kStem, 3, 2, 1}, "stem.maxpool");
  ops::conv2d(s, x2, mid_w, x3, {1, kH / 4, kW / 4, kStem, kMid, 3, 3, 2, 1}, {&mid_b, nullptr, true}, "conv3x3+relu");
  ops::conv2d(s, x3, proj_w, src, {1, kTokH, kTokW, kMid, kD, 1, 1, 1, 0}, {&proj_b}, "input_proj");
  ops::sine_position_2d(s, pos, {kTokH, kTokW, 0, 0, kD / 2}, "pos.sine2d");
  ops::eltwise(s, ops::EltOp::Add, src, &pos, qk_in, "enc.q=k=src+pos");
  ops::gemm(s, qk_in, wqk, qk, {kTokens, 2 * kD, kD}, {&bqk}, "enc.qk_proj");
  ops::gemm(s, src, wv, v, {kTokens, kD, kD}, {&bv}, "enc.v_proj");
  ops::attention(s, {&qk, 0, 2 * kD}, {&qk, kD, 2 * kD}, {&v}, nullptr, attn,
                 {1, kTokens, kTokens, kHeads, kD / kHeads}, "enc.attention");
  ops::gemm(s, attn, wo, s2, {kTokens, kD, kD}, {&bo, &src}, "enc.out_proj+residual");
  ops::layernorm(s, s2, nullptr, g1, be1, s2, kTokens, kD, 1e-5f, "enc.norm1");
  ops::gemm(s, s2, w1, ff, {kTokens, kFfn, kD}, {&b1, nullptr, true}, "enc.linear1+relu");
  ops::gemm(s, ff, w2, s4, {kTokens, kD, kFfn}, {&b2, &s2}, "enc.linear2+residual");
  ops::layernorm(s, s4, nullptr, g2, be2, s4, kTokens, kD, 1e-5f, "enc.norm2");
  ops::gemm(s, s4, wc, probs, {kTokens, kClasses, kD}, {&bc}, "class_embed");
  ops::softmax_rows(s, probs, probs, kTokens, kClasses, "class_softmax");

  double best_wall = 1e30;
  for (int i = 0; i < repeat; ++i) {
    s.run();
    best_wall = std::min(best_wall, s.wall_ms());
  }
  const Values got = probs.download();
  const Values want = reference(p, image);
  double err = 0, scale = 1e-30;
  for (size_t i = 0; i < want.size(); ++i) {
    err = std::max(err, double(std::abs(got[i] - want[i])));
    scale = std::max(scale, double(std::abs(want[i])));
  }
  err /= scale;

  std::printf("device: %s (%s tier)\n", dev.caps().name.c_str(), rt::tier_name(dev.tier()));
  if (a.has("profile")) {
    if (s.timings().empty()) std::printf("  (no timestamps on this device: wall time only)\n");
    for (const auto& t : s.timings()) std::printf("  %-28s %8.3f ms\n", t.name.c_str(), t.gpu_ms);
  }
  std::printf("demo: %zu dispatches, %zu barriers; best of %d runs: wall %.3f ms", s.dispatch_count(),
              s.barrier_count(), repeat, best_wall);
  if (!s.timings().empty()) std::printf(", GPU %.3f ms", s.gpu_ms());
  std::printf("\ndemo: max error against the CPU reference %.2e (relative to the largest output; limit %.0e): %s\n",
              err, kTolerance, err <= kTolerance ? "OK" : "MISMATCH");
  if (const int rc = validation_status(dev, "demo")) return rc;
  return err <= kTolerance ? kExitOk : kExitFailure;
}

}  // namespace odam::cli
