// odam bench kernels: GFLOP/s of the kernels at DETR-R50 shapes (800x1071 input) on the active
// device, beside an Eigen baseline on 2 threads measured in the same run, plus the cost of one
// dispatch. A benchmark, not a test: it checks nothing beyond printing a max error.
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>

#include "runtime/device.h"
#include "runtime/ops/attention.h"
#include "runtime/ops/conv2d.h"
#include "runtime/ops/eltwise.h"
#include "runtime/ops/gemm.h"
#include "runtime/ops/op_support.h"
#include "runtime/ops/winograd.h"
#include "runtime/stream.h"
#include "tools/odam/bench_timing.h"
#include "tools/odam/cli.h"

namespace odam::cli {

namespace {

using MatF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::vector<float> random_vec(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

double max_rel_err(const std::vector<float>& got, const float* want, size_t n) {
  double e = 0, s = 1e-30;
  for (size_t i = 0; i < n; ++i) {
    e = std::max(e, double(std::abs(got[i] - want[i])));
    s = std::max(s, double(std::abs(want[i])));
  }
  return e / s;
}

void row(const char* what, double flops, double dev_ms, double gpu_ms, double eigen_ms, double err) {
  std::printf("%-52s %8.2f ms %8.2f GFLOP/s %9.2f ms(gpu) | eigen %8.2f ms %8.2f GFLOP/s | x%.2f of eigen | err %.1e\n",
              what, dev_ms, flops / dev_ms * 1e-6, gpu_ms, eigen_ms, flops / eigen_ms * 1e-6, eigen_ms / dev_ms, err);
}

// Runs one recorded stream `repeats` times; returns {median wall ms, GPU ms of the last run}.
std::pair<double, double> time_stream(rt::Stream& s, int repeats) {
  const double wall = median_ms(repeats, [&] { s.run(); });
  return {wall, s.gpu_ms()};
}

// Weights as nn.Linear stores them (NK), or packed at load time (Packed4, what networks use).
void bench_gemm(rt::Device& dev, const char* what, uint32_t M, uint32_t N, uint32_t K, rt::ops::BLayout layout,
                int repeats) {
  const auto a = random_vec(size_t(M) * K, 1), b = random_vec(size_t(N) * K, 2);
  const bool packed = layout == rt::ops::BLayout::Packed4;
  const auto b_dev = packed ? rt::ops::pack_b4(b, N, K) : b;
  const rt::DType dt = rt::ops::storage_type(dev, true);
  rt::Tensor ta(dev, {M, K}, dt, "A"), tb(dev, {int64_t(b_dev.size())}, dt, "B"), tc(dev, {M, N}, dt);
  ta.upload(a);
  tb.upload(b_dev);
  rt::Stream s(dev, {true, rt::ShapeMode::Specialize});
  rt::ops::GemmShape g{M, N, K};
  g.b_layout = layout;
  rt::ops::gemm(s, ta, tb, tc, g);
  const auto [ms, gpu] = time_stream(s, repeats);

  const Eigen::Map<const MatF> A(a.data(), M, K), B(b.data(), N, K);
  MatF C(M, N);
  const double eig = median_ms(repeats, [&] { C.noalias() = A * B.transpose(); });
  row(what, 2.0 * M * N * K, ms, gpu, eig, max_rel_err(tc.download(), C.data(), C.size()));
}

// Eigen's baseline for a convolution: im2col into a buffer, then one product (timed together).
MatF eigen_im2col_conv(const rt::ops::Conv2dShape& c, const std::vector<float>& x, const std::vector<float>& w,
                       int repeats, double* ms) {
  const uint32_t oh = c.out_height(), ow = c.out_width(), k = c.kernel_h, cin = c.in_channels;
  const uint32_t K = k * k * cin;
  MatF cols(size_t(oh) * ow, K), out;
  const Eigen::Map<const MatF> Wm(w.data(), c.out_channels, K);
  *ms = median_ms(repeats, [&] {
    for (uint32_t y = 0; y < oh; ++y)
      for (uint32_t xo = 0; xo < ow; ++xo)
        for (uint32_t ky = 0; ky < k; ++ky)
          for (uint32_t kx = 0; kx < k; ++kx) {
            const int iy = int(y * c.stride + ky * c.dilation) - int(c.pad);
            const int ix = int(xo * c.stride + kx * c.dilation) - int(c.pad);
            float* dst = &cols(y * ow + xo, (ky * k + kx) * cin);
            if (iy < 0 || ix < 0 || iy >= int(c.height) || ix >= int(c.width))
              std::fill(dst, dst + cin, 0.0f);
            else
              std::copy_n(&x[(size_t(iy) * c.width + ix) * cin], cin, dst);
          }
    out.noalias() = cols * Wm.transpose();
  });
  return out;
}

void bench_conv(rt::Device& dev, const char* what, uint32_t H, uint32_t W, uint32_t cin, uint32_t cout, uint32_t k,
                uint32_t stride, int repeats) {
  const uint32_t pad = k / 2;
  const rt::ops::Conv2dShape c{1, H, W, cin, cout, k, k, stride, pad};
  const uint32_t oh = c.out_height(), ow = c.out_width(), K = k * k * cin;
  const auto x = random_vec(size_t(H) * W * cin, 3), w = random_vec(size_t(cout) * K, 4);
  const auto w_packed = rt::ops::pack_b4(w, cout, K);
  const rt::DType dt = rt::ops::storage_type(dev, true);
  rt::Tensor tx(dev, {1, H, W, cin}, dt), tw(dev, {int64_t(w_packed.size())}, dt), to(dev, {1, oh, ow, cout}, dt);
  tx.upload(x);
  tw.upload(w_packed);
  rt::Stream s(dev, {true, rt::ShapeMode::Specialize});
  rt::ops::conv2d(s, tx, tw, to, c, {}, "conv", rt::ops::BLayout::Packed4);
  const auto [ms, gpu] = time_stream(s, repeats);

  double eig = 0;
  const MatF out = eigen_im2col_conv(c, x, w, repeats, &eig);
  row(what, 2.0 * oh * ow * cout * K, ms, gpu, eig, max_rel_err(to.download(), out.data(), out.size()));
}

// A stride-1 3x3 convolution ("same" padding) four ways: the implicit gemm, Winograd F(2x2, 3x3),
// F(4x4, 3x3) and F(6x6, 3x3) (fp32 storage only), beside Eigen's im2col + gemm. The five run in turn,
// round after round, and each reports its median, so a load that comes and goes on the machine
// weighs on all of them alike. GFLOP/s count the direct convolution's 2 * OH * OW * COUT * 9 * CIN.
void bench_conv3x3(rt::Device& dev, const std::string& what, uint32_t H, uint32_t W, uint32_t cin, uint32_t cout,
                   uint32_t dil, int repeats) {
  const rt::ops::Conv2dShape c{1, H, W, cin, cout, 3, 3, 1, dil, dil};
  const uint32_t oh = c.out_height(), ow = c.out_width(), K = 9 * cin;
  const double flops = 2.0 * oh * ow * cout * K;
  const auto x = random_vec(size_t(H) * W * cin, 3), w = random_vec(size_t(cout) * K, 4);
  const rt::DType dt = rt::ops::storage_type(dev, true);
  rt::Tensor tx(dev, {1, H, W, cin}, dt), tw(dev, {int64_t(cout + 3) / 4 * 4 * K}, dt);
  tx.upload(x);
  tw.upload(rt::ops::pack_b4(w, cout, K));

  struct Method {
    std::string name;
    std::unique_ptr<rt::Stream> stream;
    std::unique_ptr<rt::Tensor> out, u, v, m;
    std::vector<double> ms;
  };
  std::vector<Method> methods;
  methods.push_back({what + ", implicit gemm", std::make_unique<rt::Stream>(dev, rt::StreamOptions{true})});
  methods.back().out = std::make_unique<rt::Tensor>(dev, std::vector<int64_t>{1, oh, ow, cout}, dt);
  rt::ops::conv2d(*methods.back().stream, tx, tw, *methods.back().out, c, {}, "conv", rt::ops::BLayout::Packed4);
  for (uint32_t m : {2u, 4u, 6u}) {
    if (dt != rt::DType::F32) break;
    const auto tiling = rt::ops::winograd_tiling(c, m);
    const auto u = rt::ops::winograd_weights(w, cout, cin, m, rt::ops::BLayout::Packed4);
    Method e{what + ", winograd F(" + std::to_string(m) + "x" + std::to_string(m) + ",3x3)",
             std::make_unique<rt::Stream>(dev, rt::StreamOptions{true})};
    e.out = std::make_unique<rt::Tensor>(dev, std::vector<int64_t>{1, oh, ow, cout});
    e.u = std::make_unique<rt::Tensor>(dev, std::vector<int64_t>{int64_t(u.size())});
    e.v = std::make_unique<rt::Tensor>(dev, std::vector<int64_t>{tiling.v_numel});
    e.m = std::make_unique<rt::Tensor>(dev, std::vector<int64_t>{tiling.m_numel});
    e.u->upload(u);
    rt::ops::conv2d_winograd(*e.stream, tx, *e.u, *e.v, *e.m, *e.out, c, m, {}, "wino", rt::ops::BLayout::Packed4);
    methods.push_back(std::move(e));
  }

  MatF want;
  std::vector<double> eig;
  for (int round = -1; round < repeats; ++round) {  // round -1 warms up
    double ms = 0;
    want = eigen_im2col_conv(c, x, w, 1, &ms);
    if (round >= 0) eig.push_back(ms);
    for (auto& e : methods) {
      const auto t0 = std::chrono::steady_clock::now();
      e.stream->run();
      if (round >= 0)
        e.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  for (auto& e : methods) {
    row(e.name.c_str(), flops, median(e.ms), e.stream->gpu_ms(), median(eig),
        max_rel_err(e.out->download(), want.data(), want.size()));
    if (!e.u) continue;
    std::string stages;
    for (const auto& t : e.stream->timings()) {
      const auto dot = t.name.rfind('.');
      stages += (stages.empty() ? "" : ", ") + t.name.substr(dot + 1) + " " + std::to_string(t.gpu_ms).substr(0, 6);
    }
    if (!stages.empty()) std::printf("  %-50s gpu ms by stage (last run): %s\n", "", stages.c_str());
  }
}

void bench_attention(rt::Device& dev, const char* what, uint32_t tokens, uint32_t heads, uint32_t head_dim,
                     int repeats) {
  const uint32_t d = heads * head_dim;
  const auto q = random_vec(size_t(tokens) * d, 5), k = random_vec(size_t(tokens) * d, 6),
             v = random_vec(size_t(tokens) * d, 7);
  rt::Tensor tq(dev, {tokens, d}), tk(dev, {tokens, d}), tv(dev, {tokens, d}), to(dev, {tokens, d});
  tq.upload(q);
  tk.upload(k);
  tv.upload(v);
  rt::Stream s(dev, {true, rt::ShapeMode::Specialize});
  rt::ops::attention(s, {&tq}, {&tk}, {&tv}, nullptr, to, {1, tokens, tokens, heads, head_dim});
  const auto [ms, gpu] = time_stream(s, repeats);

  // Baseline: per head, scores = QK^T / sqrt(d), row softmax, times V (Eigen products).
  const Eigen::Map<const MatF> Q(q.data(), tokens, d), Kt(k.data(), tokens, d), V(v.data(), tokens, d);
  MatF out(tokens, d), scores(tokens, tokens);
  const float scale = 1.0f / std::sqrt(float(head_dim));
  const double eig = median_ms(repeats, [&] {
    for (uint32_t h = 0; h < heads; ++h) {
      const auto cols = Eigen::seqN(h * head_dim, head_dim);
      scores.noalias() = scale * Q(Eigen::all, cols) * Kt(Eigen::all, cols).transpose();
      scores = (scores.colwise() - scores.rowwise().maxCoeff()).array().exp();
      scores.array().colwise() /= scores.rowwise().sum().array();
      out(Eigen::all, cols).noalias() = scores * V(Eigen::all, cols);
    }
  });
  row(what, 4.0 * tokens * tokens * d, ms, gpu, eig, max_rel_err(to.download(), out.data(), out.size()));
}

void bench_dispatch(rt::Device& dev, int repeats) {
  constexpr int kDispatches = 200;
  const rt::DType dt = rt::ops::storage_type(dev, true);
  rt::Tensor a(dev, {64}, dt), b(dev, {64}, dt);
  a.upload(std::vector<float>(64, 1.0f));
  b.upload(std::vector<float>(64, 0.0f));
  rt::Stream chain(dev);  // each step reads the previous one's output: a barrier between all
  for (int i = 0; i < kDispatches; ++i)
    rt::ops::eltwise(chain, rt::ops::EltOp::Add, (i % 2) ? b : a, &a, (i % 2) ? a : b);
  rt::Stream empty(dev);
  rt::ops::eltwise(empty, rt::ops::EltOp::Add, a, &a, b);
  const double one = median_ms(repeats, [&] { empty.run(); });
  const double many = median_ms(repeats, [&] { chain.run(); });
  std::printf("%-52s %8.1f us per dispatch (%d dependent dispatches: %.2f ms; a 1-dispatch submission: %.3f ms)\n",
              "dispatch overhead", (many - one) / (kDispatches - 1) * 1e3, kDispatches, many, one);
}

}  // namespace

int cmd_bench(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help", "quick", "fp16", "losses", "profile"},
                       {"device", "repeat", "weights", "config", "python", "short-weight", "tracks"});
  const std::string what = a.positional.size() == 1 ? a.positional[0] : "";
  if (a.has("help") || (what != "kernels" && what != "associate" && what != "fit")) {
    if (!a.has("help")) {
      std::string got = "nothing";
      for (size_t i = 0; i < a.positional.size(); ++i) got = (i ? got + " " : "'") + a.positional[i];
      if (!a.positional.empty()) got += "'";
      std::fprintf(stderr, "odam bench: expected kernels, associate or fit, got %s (usage on stdout)\n", got.c_str());
    }
    std::printf(
        "usage: odam bench kernels [--device NAME|INDEX] [--repeat N] [--quick] [--fp16]\n"
        "GFLOP/s of gemm, conv and attention at DETR-R50 shapes (800x1071 input) on the device, beside\n"
        "Eigen on 2 threads in the same run, and the per-dispatch overhead. --quick uses fewer shapes;\n"
        "--fp16 stores gemm/conv operands as fp16 where the portable tier runs ($ODAM_TIER=portable).\n"
        "usage: odam bench associate [--tracks N] [--profile] [--weights W [--config YAML]] [--python PY]\n"
        "                            [--device NAME|INDEX] [--repeat N]\n"
        "Milliseconds per association step (N tracks, default 60, x 30 detections) on the device, with the\n"
        "released padded windows and the packed ones, for 100-step histories and for tracks as long as the\n"
        "bundled sample's, beside the PyTorch reference (tools/python/bench_associator.py, CPU, 2 threads)\n"
        "in the same run; random released-size weights from the reference unless --weights. --profile: GPU\n"
        "time per stage and the host's share.\n"
        "usage: odam bench fit [--python PY] [--repeat N] | --losses [--short-weight W]\n"
        "Milliseconds per full back-end fit of one object (1000 surface points, 100 views) with Ceres, beside\n"
        "a PyTorch Adam implementation of the released loss (tools/python/bench_fit_adam.py) in the same run,\n"
        "with the 3D IoU of both results. --losses: the mean IoU of every loss and prior on simulated scans.\n");
    return a.has("help") ? kExitOk : kExitBadInput;
  }
  const int repeats = a.get_int_in("repeat", 5, 1, kMaxRepeat);
  if (what == "associate") return bench_associate(a, repeats);
  if (what == "fit") return bench_fit(a, repeats);
  Eigen::setNbThreads(2);
  rt::DeviceOptions o;
  o.device = a.get("device");
  o.fp16 = a.has("fp16");
  rt::Device dev(o);
  for (const auto& n : dev.notes()) std::fprintf(stderr, "odam bench: note: %s\n", n.c_str());
  std::printf("device: %s (%s tier, %s gemm/conv storage), eigen threads: %d\n", dev.caps().name.c_str(),
              rt::tier_name(dev.tier()), rt::ops::storage_type(dev, true) == rt::DType::F16 ? "fp16" : "fp32",
              Eigen::nbThreads());
  using rt::ops::BLayout;
  bench_gemm(dev, "gemm 1000x256x2048 FFN down, NK", 1000, 256, 2048, BLayout::NK, repeats);
  bench_gemm(dev, "gemm 1000x256x2048 FFN down, packed", 1000, 256, 2048, BLayout::Packed4, repeats);
  bench_gemm(dev, "gemm 1000x2048x256 FFN up, packed", 1000, 2048, 256, BLayout::Packed4, repeats);
  if (!a.has("quick")) bench_gemm(dev, "gemm 850x768x256 in_proj, packed", 850, 768, 256, BLayout::Packed4, repeats);
  bench_conv3x3(dev, "conv3x3 256->256 @50x67 layer3", 50, 67, 256, 256, 1, repeats);
  if (!a.has("quick")) bench_conv3x3(dev, "conv3x3 512->512 d2 @50x67 layer4", 50, 67, 512, 512, 2, repeats);
  bench_conv(dev, "conv1x1 1024->256 @50x67, packed", 50, 67, 1024, 256, 1, 1, repeats);
  if (!a.has("quick")) bench_conv(dev, "conv1x1 2048->256 @25x34 input_proj", 25, 34, 2048, 256, 1, 1, repeats);
  // The backbone's shortest reductions (K = 64) over its largest maps: layer1's conv3 and downsample.
  if (!a.has("quick")) bench_conv(dev, "conv1x1 64->256 @200x268 layer1", 200, 268, 64, 256, 1, 1, repeats);
  bench_attention(dev, "attention 850 tokens 8x32 (encoder)", 850, 8, 32, repeats);
  bench_dispatch(dev, repeats);
  return kExitOk;
}

}  // namespace odam::cli
