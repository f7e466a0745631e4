// `odam fit` end to end: a simulated object's OBS.json in, map.json on stdout with the object
// recovered, objects.ply beside it, and exit code 2 with one line on bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "host/backend/json_matrix.h"
#include "reference/scenes/backend.h"
#include "tests/support/cli_test.h"

namespace odam::backend {
namespace {

using FitCli = odam::test::CliTest;
using namespace test;

nlohmann::json obs_json(const Simulated& s, const std::string& cls) {
  nlohmann::json views = nlohmann::json::array();
  for (const View& v : s.views) views.push_back({{"T_wc", matrix_to_json(v.t_wc)}, {"box", v.box}});
  return {{"class", cls},
          {"init", {{"center", s.average.t_wo}, {"yaw", s.average.yaw_wo}, {"size", s.average.dims}}},
          {"observations", views}};
}

TEST_F(FitCli, RecoversTheObjectsAndWritesThePly) {
  const Simulated table = simulate_class(1, 30, 81), chair = simulate_class(5, 8, 82);  // 8 views: too few
  const nlohmann::json in = {{"K", matrix_to_json(camera().k)},
                             {"width", camera().width},
                             {"height", camera().height},
                             {"objects", {obs_json(table, "table"), obs_json(chair, "chair")}}};
  const auto path = write("obs.json", in.dump());
  ASSERT_EQ(odam("fit --input " + path.string() + " --ply " + (dir() / "objects.ply").string()), 0) << err;
  const auto map = nlohmann::json::parse(out);
  ASSERT_EQ(map["objects"].size(), 2u);
  const auto& t = map["objects"][0];
  EXPECT_EQ(t["class"], "table");
  EXPECT_EQ(t["n_views"], 30);
  EXPECT_EQ(t["optimised"], true);
  const auto& b = t["box"];
  const Box3D box{b["center"].get<std::array<double, 3>>(), b["size"].get<std::array<double, 3>>(),
                  b["yaw"].get<double>()};
  EXPECT_GT(odam::iou(box, table.truth), 0.9);
  EXPECT_EQ(t["observations"].size(), 30u);
  EXPECT_EQ(t["observations"][29], 29);
  const auto& c = map["objects"][1];
  EXPECT_EQ(c["optimised"], false);  // keeps its init
  EXPECT_NEAR(c["center"][0].get<double>(), chair.average.t_wo[0], 1e-9);
  EXPECT_EQ(map["meta"]["prior"], "paper");
  EXPECT_EQ(map["meta"]["loss"], "robust");
  EXPECT_EQ(map["meta"]["anchor"], "none");  // odam fit's default: the paper's free fit
  EXPECT_EQ(read("objects.ply").rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
}

TEST_F(FitCli, BadInputIsExitCodeTwoWithOneLine) {
  EXPECT_EQ(odam("fit --input " + (dir() / "missing.json").string()), 2);
  EXPECT_NE(err.find("missing.json"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  const auto path =
      write("obs.json", R"({"K": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "width": 10, "height": 10, "objects": []})");
  EXPECT_EQ(odam("fit --input " + path.string() + " --representation sphere"), 2);
  EXPECT_NE(err.find("--representation expects superquadric|cuboid|rounded-cuboid|ellipsoid, got 'sphere'"),
            std::string::npos)
      << err;
  EXPECT_EQ(odam("fit --input " + path.string() + " --anchor average"), 2);
  EXPECT_NE(err.find("--anchor expects none|detections, got 'average'"), std::string::npos) << err;
  EXPECT_EQ(odam("fit --input " + path.string() + " --box-sigma 0"), 2);
  EXPECT_NE(err.find("--box-sigma expects a sigma in [0.1, 1000] px, got '0'"), std::string::npos) << err;
  EXPECT_EQ(odam("fit --input " + path.string() + " --anchor detections --anchor-size-rel 0.02 --box-sigma 8"), 0)
      << err;
  EXPECT_EQ(odam("fit --input " + path.string() + " --prior-file " + path.string()), 2);
  EXPECT_NE(err.find("obs.json: missing \"format\""), std::string::npos) << err;  // not a scale prior
  EXPECT_EQ(odam("fit --input " + path.string() + " --prior none --prior-file " + (dir() / "absent.json").string()), 0)
      << err;  // without a prior the file is not needed
  EXPECT_EQ(odam("fit"), 2);
  EXPECT_EQ(odam("fit --help"), 0);
  EXPECT_NE(out.find("usage: odam fit --input OBS.json"), std::string::npos);
}

}  // namespace
}  // namespace odam::backend
