#include "host/detector/architecture.h"

#include <gtest/gtest.h>

#include "host/core/error.h"
#include "tests/host/detector/tiny_checkpoint.h"

namespace odam::detector {
namespace {

std::string error_of(const test::TinyCheckpoint& t, const std::string& name) {
  const auto path = t.write(name);
  try {
    infer_architecture(io::read_checkpoint(path));
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DetectorArchitecture, InfersEverySizeFromTheTensors) {
  const Architecture a = infer_architecture(io::read_checkpoint(test::TinyCheckpoint().write("ok")));
  EXPECT_EQ(a.block, BlockKind::Basic);
  EXPECT_EQ(a.blocks, (std::array<uint32_t, 4>{1, 1, 1, 1}));
  EXPECT_EQ(a.widths, (std::array<uint32_t, 4>{8, 16, 32, 64}));
  EXPECT_EQ(a.resnet_depth(), 10u);
  EXPECT_EQ(a.backbone_channels, 64u);
  EXPECT_EQ(a.d_model, 16u);
  EXPECT_EQ(a.heads, 8u) << "no args.nheads in a .safetensors: the default";
  EXPECT_EQ(a.ffn, 32u);
  EXPECT_EQ(a.encoder_layers, 1u);
  EXPECT_EQ(a.decoder_layers, 1u);
  EXPECT_EQ(a.queries, 5u);
  EXPECT_EQ(a.classes, 2u);
  EXPECT_EQ(a.angle_bins, 30u);
  EXPECT_FALSE(a.downsamples(0, 0));
  EXPECT_TRUE(a.downsamples(1, 0));
}

TEST(DetectorArchitecture, MissingKeyNamesTheFileAndTheKey) {
  test::TinyCheckpoint t;
  t.remove("transformer.decoder.layers.0.norm2.bias");
  const std::string e = error_of(t, "missing");
  EXPECT_NE(e.find("missing.safetensors"), std::string::npos) << e;
  EXPECT_NE(e.find("'transformer.decoder.layers.0.norm2.bias'"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
}

TEST(DetectorArchitecture, MissingDownsampleIsAnError) {
  test::TinyCheckpoint t;
  t.remove("backbone.0.body.layer2.0.downsample.0.weight");
  const std::string e = error_of(t, "no_downsample");
  EXPECT_NE(e.find("'backbone.0.body.layer2.0.downsample.0.weight'"), std::string::npos) << e;
}

TEST(DetectorArchitecture, WrongShapeNamesTheKeyAndBothShapes) {
  test::TinyCheckpoint t;
  t.shape("bbox_embed.layers.1.weight") = {16, 15};
  const std::string e = error_of(t, "shape");
  EXPECT_NE(e.find("shape.safetensors: key 'bbox_embed.layers.1.weight' has shape [16,15], expected [16,16]"),
            std::string::npos)
      << e;
}

TEST(DetectorArchitecture, InconsistentWidthsAreCaughtWhereTheyMeet) {
  test::TinyCheckpoint t;
  t.shape("input_proj.weight") = {16, 63, 1, 1};
  const std::string e = error_of(t, "proj");
  EXPECT_NE(e.find("'input_proj.weight' has shape [16,63,1,1], expected [16,64,1,1]"), std::string::npos) << e;
}

TEST(DetectorArchitecture, PreNormTransformerIsRejected) {
  test::TinyCheckpoint t;
  t.linear("transformer.encoder.norm", 16, 0);
  EXPECT_NE(error_of(t, "prenorm").find("pre-norm"), std::string::npos);
}

TEST(DetectorArchitecture, HeadsMustDivideTheModelWidth) {
  const std::string e = error_of(test::TinyCheckpoint(12), "heads");  // 12 is not a multiple of 8
  EXPECT_NE(e.find("d_model 12 with 8 heads"), std::string::npos) << e;
}

}  // namespace
}  // namespace odam::detector
