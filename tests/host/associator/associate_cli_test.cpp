// `odam associate` end to end on the fixtures: OUT.json against PyTorch, and exit code 2 with one
// line on stderr on bad input. ODAM_CLI is the odam executable's path (tests/host/CMakeLists.txt).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "tests/host/associator/fixtures.h"
#include "tests/support/cli_test.h"

namespace odam {
namespace {

class AssociateCli : public test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    fixture = test::associator_fixture("default");
    if (fixture.empty()) FAIL() << "ODAM_ASSOCIATOR_FIXTURES is not set (ctest sets it)";
  }
  std::string weights() const { return "--weights " + (fixture / "associator.pth").string(); }
  void expect_bad_input(const std::string& args, const std::string& mention) {
    EXPECT_EQ(odam("associate " + args), 2) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
    EXPECT_NE(err.find(mention), std::string::npos) << err;
  }
  std::filesystem::path fixture;
};

TEST_F(AssociateCli, ReproducesPyTorch) {
  for (const char* problem : {"m_gt_n", "n1"}) {
    const auto raw = dir() / "out.json";
    ASSERT_EQ(odam("associate " + weights() + " --config " + (fixture / "config.yaml").string() + " --input " +
                   (fixture / (std::string(problem) + ".in.json")).string() + " --raw " + raw.string()),
              0)
        << err;
    const nlohmann::json got = test::read_fixture_json(raw);
    const nlohmann::json want = test::read_fixture_json(fixture / (std::string(problem) + ".out.json"));
    EXPECT_EQ(got.at("matches"), want.at("matches")) << problem;
    const auto& g = got.at("log_assignment");
    const auto& w = want.at("log_assignment");
    ASSERT_EQ(g.size(), w.size());
    double e = 0;
    for (size_t i = 0; i < w.size(); ++i) {
      ASSERT_EQ(g[i].size(), w[i].size());
      for (size_t j = 0; j < w[i].size(); ++j) e = std::max(e, std::abs(g[i][j].get<double>() - w[i][j].get<double>()));
    }
    EXPECT_LE(e, test::kAssociatorTolerance) << problem;
    EXPECT_NE(out.find("matched"), std::string::npos) << out;
  }
}

TEST_F(AssociateCli, BadInputIsOneLineAndExitCode2) {
  const std::string in = " --input " + (fixture / "m1.in.json").string(), raw = " --raw " + (dir() / "o.json").string();
  expect_bad_input(in + raw, "--weights");
  expect_bad_input(weights() + raw, "--input");
  expect_bad_input(weights() + in, "--raw");
  expect_bad_input(weights() + in + raw + " --frobnicate 1", "frobnicate");
  expect_bad_input(weights() + " --input " + (dir() / "missing.json").string() + raw, "missing.json");
  write("syntax.json", "{\"tracks\": [");
  expect_bad_input(weights() + " --input " + (dir() / "syntax.json").string() + raw, "syntax.json");
  write("short.json", "{\"tracks\": [[[1, 2, 3]]], \"detections\": [[1, 2, 3]]}");
  expect_bad_input(weights() + " --input " + (dir() / "short.json").string() + raw, "tracks[0][0]");
  write("nodets.json", "{\"tracks\": [[[]]], \"detections\": []}");
  expect_bad_input(weights() + " --input " + (dir() / "nodets.json").string() + raw, "detections");
  write("bad.yaml", "GNN_layers: [self, sideways]\n");
  expect_bad_input(weights() + " --config " + (dir() / "bad.yaml").string() + in + raw, "sideways");
  write("fewer.yaml", "GNN_layers: [self, cross]\n");
  expect_bad_input(weights() + " --config " + (dir() / "fewer.yaml").string() + in + raw, "gnn.layers");
}

}  // namespace
}  // namespace odam
