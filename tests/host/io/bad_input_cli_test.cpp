// The bad-input campaign's reproductions (issue 26) that reach odam through its input files:
// each exits with code 2 and one line on stderr that names the thing, and runs nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "tests/host/io/builders.h"
#include "tests/support/cli_test.h"

namespace odam {
namespace {

class BadInputCli : public test::CliTest {
 protected:
  // `odam ARGS` exits with 2 and prints one line on stderr that contains `what`.
  void expect_refused(const std::string& args, const std::string& what) {
    SCOPED_TRACE(args);
    EXPECT_EQ(odam(args), 2) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find(what), std::string::npos) << err;
  }
  static std::string asset(const std::string& name) { return std::string(ODAM_SOURCE_DIR) + "/assets/" + name; }
  static std::string sample_image() { return asset("sample/synth1000_0000/color/0.jpg"); }
};

TEST_F(BadInputCli, DetectorNamingADangerousGlobalIsRefusedAndRunsNothing) {
  const auto pwned = dir() / "PWNED";
  for (const auto& [module, name] : std::vector<std::pair<std::string, std::string>>{
           {"os", "system"}, {"posix", "system"}, {"builtins", "eval"}, {"subprocess", "Popen"}}) {
    test::PickleBuilder evil;
    evil.str("evil").global(module, name).str("touch " + pwned.string()).op(0x85).op('R');
    const auto bytes = test::with_root_entry(io::ZipArchive::open(asset("detector.pth")), evil).build();
    const auto path = write("evil.pth", std::string(bytes.begin(), bytes.end()));
    expect_refused("detect --weights " + path.string() + " --image " + sample_image(),
                   "refuses the global " + module + "." + name + " in entry 'evil'");
    EXPECT_FALSE(std::filesystem::exists(pwned));
  }
}

// Case 3: nesting 100,000 deep once overflowed the stack (nlohmann recursion, the config scan).
TEST_F(BadInputCli, DeepNestingIsRefusedEverywhereJsonIsRead) {
  const std::string open(100000, '['), close(100000, ']');
  const std::string header = R"({"w":{"dtype":"F32","shape":)" + open + close + R"(,"data_offsets":[0,64]}})";
  test::Bytes st;
  test::put_le(st, header.size(), 8);
  st.insert(st.end(), header.begin(), header.end());
  st.resize(st.size() + 64);
  const auto deep = write("deep.safetensors", std::string(st.begin(), st.end()));
  expect_refused("detect --weights " + deep.string() + " --image " + sample_image(),
                 deep.string() + ": safetensors header: JSON nests deeper than 100 levels");

  // The associator config, three ways: nested objects, a deep list under a key it reads, and
  // one under a key it skips.
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  objects += "1" + std::string(100000, '}');
  const std::string configs[] = {objects, R"({"GNN_layers": )" + open + close + "}",
                                 R"({"other": )" + open + close + "}"};
  for (const std::string& text : configs) {
    const auto config = write("deep.json", text);
    expect_refused("associate --weights " + asset("associator.pth") + " --config " + config.string() +
                       " --input x.json --raw y.json",
                   config.string() + ": JSON nests deeper than 100 levels");
  }
  const auto pred = write("pred.json", R"({"objects": )" + open + close + "}");
  expect_refused("eval --pred " + pred.string() + " --gt " + asset("sample/synth1000_0000/gt/objects.json"),
                 pred.string() + ": JSON nests deeper than 100 levels");
}

// Case 5: a number beyond double range, in each file it can reach.
TEST_F(BadInputCli, NumberOutOfRangeIsInvalidJson) {
  const auto inf = write("inf.json", R"({"objects": [1e999]})");
  const std::string gt = asset("sample/synth1000_0000/gt/objects.json"), bad = inf.string();
  const std::string why = bad + ": not valid JSON: number overflow parsing '1e999'";
  expect_refused("eval --pred " + bad + " --gt " + gt, why);
  expect_refused("eval --pred " + write("map.json", R"({"objects": []})").string() + " --gt " + bad, why);
  expect_refused("fit --input " + bad, why);
  expect_refused("run " + asset("sample/synth1000_0000") + " --detections " + bad + " --out " + (dir() / "o").string(),
                 why);
  EXPECT_FALSE(std::filesystem::exists(dir() / "o"));
}

// Case 5: sizes and counts that would allocate gigabytes or run for minutes.
TEST_F(BadInputCli, AbsurdSizesAndCountsAreRefused) {
  const std::string detect = "detect --weights " + asset("detector.pth") + " --image " + sample_image();
  expect_refused(detect + " --short-side 100000", "--short-side expects an integer from 1 to 2048, got 100000");
  expect_refused(detect + " --max-size 100000", "--max-size expects an integer from 1 to 2048, got 100000");
  expect_refused("fit --input x.json --points 2000000000",
                 "--points expects an integer from 4 to 100000, got 2000000000");
  expect_refused("fit --input x.json --iterations 100000000", "--iterations expects an integer from 1 to 10000");
}

// Case 5 and 9: a small PNG whose header claims a huge picture is refused from its header.
TEST_F(BadInputCli, HugeDeclaredImageIsRefusedBeforeDecoding) {
  test::Bytes png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (const std::uint32_t v : {100000u, 100000u})
    for (int s = 24; s >= 0; s -= 8) png.push_back(std::uint8_t(v >> s));
  png.insert(png.end(), {8, 2, 0, 0, 0, 0, 0, 0, 0});  // the rest, CRC included, need not be read
  const auto huge = write("huge.png", std::string(png.begin(), png.end()));
  expect_refused("detect --weights " + asset("detector.pth") + " --image " + huge.string(),
                 huge.string() + ": the header declares 100000x100000 pixels, more than the limit of 64 megapixels");
  expect_refused("profile --weights " + asset("detector.pth") + " --image " + huge.string(), "100000x100000 pixels");
}

// Case 11: a usage error is one line on stderr, and the usage on stdout.
TEST_F(BadInputCli, UsageErrorsSayWhatIsWrongOnStderr) {
  expect_refused("fit", "odam fit: --input OBS.json is required");
  EXPECT_NE(out.find("usage: odam fit"), std::string::npos) << out;
  expect_refused("bench everything", "odam bench: expected kernels, associate or fit, got 'everything'");
  EXPECT_NE(out.find("usage: odam bench"), std::string::npos) << out;
  expect_refused("bench", "got nothing");
}

}  // namespace
}  // namespace odam
