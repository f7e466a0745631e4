// Elementwise kernels against the Eigen reference, over tiers, shape paths and fp16 storage.
#include "runtime/ops/eltwise.h"
#include "reference/eltwise.h"
#include "tests/support/vulkan_test.h"

namespace odam::test {
namespace {

struct EltCase {
  rt::ops::EltOp op;
  ref::Elt ref;
  const char* name;
};
const EltCase kOps[] = {{rt::ops::EltOp::Add, ref::Elt::Add, "add"},
                        {rt::ops::EltOp::Mul, ref::Elt::Mul, "mul"},
                        {rt::ops::EltOp::Relu, ref::Elt::Relu, "relu"},
                        {rt::ops::EltOp::Sigmoid, ref::Elt::Sigmoid, "sigmoid"},
                        {rt::ops::EltOp::AddRelu, ref::Elt::AddRelu, "add_relu"}};

class EltwiseTest : public KernelTest {};

// fp32: a few ulps of the result; fp16: one fp16 rounding of the output (2^-11).
double tolerance(rt::DType t) { return t == rt::DType::F16 ? 1e-3 : 1e-6; }

TEST_P(EltwiseTest, MatchesReferenceFullAndBroadcast) {
  // {rows, cols, broadcast b over rows}; includes 1 and sizes that are not multiples of 256.
  const int64_t shapes[][3] = {{1, 1, 0}, {1, 7, 0}, {3, 257, 0}, {37, 64, 1}, {5, 3, 1}, {1000, 256, 0}};
  uint32_t seed = 1;
  for (const auto& c : kOps) {
    for (const auto& sh : shapes) {
      const int64_t n = sh[0] * sh[1], nb = sh[2] ? sh[1] : n;
      const auto a = as_stored(random_values(n, seed++, -4, 4), dtype());
      const auto b = as_stored(random_values(nb, seed++, -4, 4), dtype());
      auto ta = tensor(a, {sh[0], sh[1]}, "a");
      auto tb = tensor(b, {nb}, "b");
      auto out = zeros({sh[0], sh[1]});
      rt::Stream s(device(), stream_options());
      rt::ops::eltwise(s, c.op, ta, &tb, out);
      s.run();
      const bool unary = c.ref == ref::Elt::Relu || c.ref == ref::Elt::Sigmoid;
      expect_close(out.download(), ref::eltwise(c.ref, a, unary ? std::vector<float>{} : b), tolerance(dtype()),
                   std::string(c.name) + " " + std::to_string(sh[0]) + "x" + std::to_string(sh[1]));
    }
  }
}

TEST_P(EltwiseTest, InPlaceChainGetsBarriers) {
  // x = relu(x + b) three times in one stream: each step reads what the previous wrote.
  const auto x0 = as_stored(random_values(999, 7, -1, 1), dtype());
  const auto b = as_stored(random_values(999, 8, -0.5f, 0.5f), dtype());
  auto x = tensor(x0, {999}, "x");
  auto tb = tensor(b, {999}, "b");
  rt::Stream s(device(), stream_options());
  for (int i = 0; i < 3; ++i) rt::ops::eltwise(s, rt::ops::EltOp::AddRelu, x, &tb, x);
  s.run();
  EXPECT_EQ(s.barrier_count(), 2u);
  std::vector<double> want(x0.begin(), x0.end());
  for (int i = 0; i < 3; ++i)
    for (size_t j = 0; j < want.size(); ++j) {
      want[j] = std::max(0.0, want[j] + b[j]);
      if (dtype() == rt::DType::F16 && i < 2) want[j] = as_stored({static_cast<float>(want[j])}, dtype())[0];
    }
  expect_close(x.download(), want, tolerance(dtype()), "chain");
}

INSTANTIATE_TEST_SUITE_P(Configs, EltwiseTest, ::testing::ValuesIn(all_configs()), config_name);

}  // namespace
}  // namespace odam::test
