#include "host/io/checkpoint.h"

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <nlohmann/json.hpp>

#include "host/core/error.h"
#include "tests/host/io/builders.h"

namespace odam::test {
namespace {

using io::Checkpoint;
using io::read_checkpoint;

std::string error_reading(const std::filesystem::path& p) {
  return error_of([&] { read_checkpoint(p); });
}

// A .pth holding `pickle` as <archive>/data.pkl and the given storages as <archive>/data/<key>.
Bytes pth(const Bytes& pickle, const std::vector<std::pair<std::string, Bytes>>& storages = {},
          const std::string& archive = "archive") {
  ZipBuilder b;
  b.items.push_back({archive + "/data.pkl", pickle});
  for (const auto& [key, data] : storages) b.items.push_back({archive + "/data/" + key, data});
  b.items.push_back({archive + "/version", bytes_of("3\n")});
  return b.build();
}

Bytes floats(std::initializer_list<float> values) {
  Bytes b(values.size() * 4);
  std::memcpy(b.data(), std::data(values), b.size());
  return b;
}

// {"w": a float32 view of storage "0"}
Bytes one_tensor_pickle(std::string_view type, std::uint8_t numel, std::uint8_t offset, std::uint8_t size,
                        std::uint8_t stride) {
  PickleBuilder p;
  p.proto().op('}').str("w").tensor1d(type, "0", numel, offset, size, stride).op('s');
  return p.stop();
}

// Every tensor of the three fixtures against the values PyTorch wrote beside them, bit for bit.
TEST(Checkpoint, MatchesTorchValuesExactly) {
  ODAM_REQUIRE_IO_FIXTURES();
  const auto dir = io_fixtures();
  const Bytes blob = io::read_file(dir / "expected.bin");
  const Bytes manifest = io::read_file(dir / "expected.json");
  const auto expected = nlohmann::json::parse(manifest.begin(), manifest.end());
  ASSERT_EQ(expected.size(), 3u);
  for (const auto& [file, tensors] : expected.items()) {
    SCOPED_TRACE(file);
    const Checkpoint ck = read_checkpoint(dir / file);
    std::vector<std::string> names;
    for (const auto& t : tensors) names.push_back(t["name"]);
    EXPECT_EQ(ck.names(), names);
    for (const auto& want : tensors) {
      const auto& t = ck.tensor(want["name"].get<std::string>());
      SCOPED_TRACE(t.name());
      EXPECT_EQ(io::dtype_name(t.dtype()), want["dtype"].get<std::string>());
      EXPECT_EQ(t.shape(), want["shape"].get<std::vector<std::int64_t>>());
      const std::size_t offset = want["offset"], bytes = want["bytes"];
      ASSERT_LE(offset + bytes, blob.size());
      const void* got = t.dtype() == io::DType::float32   ? static_cast<const void*>(t.f32().data())
                        : t.dtype() == io::DType::float16 ? static_cast<const void*>(t.f16().data())
                                                          : static_cast<const void*>(t.i64().data());
      const std::size_t item = t.dtype() == io::DType::float16 ? 2 : t.dtype() == io::DType::int64 ? 8 : 4;
      ASSERT_EQ(static_cast<std::size_t>(t.numel()) * item, bytes);
      EXPECT_TRUE(bytes == 0 || std::memcmp(got, blob.data() + offset, bytes) == 0);
      if (t.dtype() != io::DType::int64) {
        const std::vector<float> widened = t.as_float();
        const std::size_t at = want.value("float_offset", offset);
        ASSERT_LE(at + widened.size() * 4, blob.size());
        EXPECT_TRUE(widened.empty() || std::memcmp(widened.data(), blob.data() + at, widened.size() * 4) == 0);
      }
    }
  }
}

TEST(Checkpoint, KeepsTheTopLevelObject) {
  ODAM_REQUIRE_IO_FIXTURES();
  const Checkpoint ck = read_checkpoint(io_fixtures() / "full.pth");
  EXPECT_EQ(ck.root().find("epoch")->as_int(), 7);
  const auto& args = ck.root().find("args")->as_object();
  EXPECT_EQ(args.type.module + "." + args.type.name, "argparse.Namespace");
  EXPECT_EQ(args.state->find("lr")->as_float(), 1e-4);
  EXPECT_EQ(args.state->find("name")->as_str(), "x");
  const auto& extra = *ck.root().find("extra");
  EXPECT_EQ(extra.find("a")->as_int(), 1);
  const auto& b = extra.find("b")->items();
  ASSERT_EQ(b.size(), 8u);
  EXPECT_EQ(b[0]->as_float(), 1.5);
  EXPECT_EQ(b[1]->as_str(), "s");
  EXPECT_TRUE(b[2]->is_none());
  EXPECT_TRUE(b[3]->as_bool());
  EXPECT_EQ(b[5]->items().size(), 3u);
  EXPECT_EQ(b[7]->as_int(), -(std::int64_t{1} << 40));
  EXPECT_EQ(ck.root().find("device")->as_object().args[0]->as_str(), "cpu");
  // The state dict's own attributes survive too.
  EXPECT_NE(ck.root().find("model")->as_dict().state, nullptr);
  EXPECT_TRUE(read_checkpoint(io_fixtures() / "tensors.safetensors").root().is_none());
}

TEST(Checkpoint, ExpectChecksShapesAndNamesTheKey) {
  ODAM_REQUIRE_IO_FIXTURES();
  const auto path = io_fixtures() / "full.pth";
  const Checkpoint ck = read_checkpoint(path);
  EXPECT_EQ(ck.expect("views.slice", {3, 3}).as_float(), (std::vector<float>{1, 1.5, 2, 4, 4.5, 5, 7, 7.5, 8}));
  EXPECT_EQ(ck.expect("scalar", {}).f32()[0], 3.25f);
  EXPECT_EQ(error_of([&] {
              ck.expect("views.slice", {3, 4});
            }),
            path.string() + ": key 'views.slice' has shape [3,3], expected [3,4]");
  EXPECT_EQ(error_of([&] { ck.tensor("long").as_float(); }),
            path.string() + ": key 'long' is int64, expected float32 or float16");
  EXPECT_EQ(error_of([&] { ck.tensor("half").f32(); }), path.string() + ": key 'half' is float16, expected float32");
}

TEST(Checkpoint, MissingKeyListsTheNearestKeys) {
  ODAM_REQUIRE_IO_FIXTURES();
  const auto path = io_fixtures() / "full.pth";
  const Checkpoint ck = read_checkpoint(path);
  EXPECT_TRUE(ck.has("1.num_batches_tracked"));
  EXPECT_FALSE(ck.has("views.slise"));
  EXPECT_EQ(error_of([&] { ck.tensor("views.slise"); }),
            path.string() +
                ": no tensor 'views.slise' among its 19 tensors; nearest: 'views.slice', 'views.base', "
                "'views.strided'");
}

TEST(Checkpoint, ArchiveFolderNameIsFree) {
  ODAM_REQUIRE_IO_FIXTURES();
  ZipBuilder b = ZipBuilder::copy_of(io::ZipArchive::open(io_fixtures() / "plain.pth"));
  for (auto& item : b.items) item.name = "anything else" + item.name.substr(item.name.find('/'));
  b.zip64 = true;
  const ScratchDir scratch;
  const Checkpoint ck = read_checkpoint(scratch.write("renamed.pth", b.build()));
  EXPECT_EQ(ck.names(), (std::vector<std::string>{"weight", "bias"}));
  EXPECT_EQ(ck.expect("weight", {3, 4}).f32().size(), 12u);
}

TEST(Checkpoint, CorruptArchivesNameTheFileAndEntry) {
  ODAM_REQUIRE_IO_FIXTURES();
  const auto original = io_fixtures() / "full.pth";
  const io::ZipArchive zip = io::ZipArchive::open(original);
  const Bytes bytes = io::read_file(original);
  const ScratchDir scratch;

  Bytes cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2));
  const auto truncated = scratch.write("truncated.pth", cut);
  EXPECT_EQ(error_reading(truncated),
            truncated.string() + ": truncated zip archive (no end-of-central-directory record)");

  Bytes flipped = bytes;
  flipped[zip.find("full/data/9")->data_offset + 5] ^= 0x40;
  const auto crc = scratch.write("flipped.pth", flipped);
  const std::string crc_error = error_reading(crc);
  EXPECT_EQ(crc_error.rfind(crc.string() + ": entry 'full/data/9' is corrupt: its CRC-32 is 0x", 0), 0u) << crc_error;

  ZipBuilder no_pkl = ZipBuilder::copy_of(zip);
  no_pkl.remove("full/data.pkl");
  const auto missing_pkl = scratch.write("no_pkl.pth", no_pkl.build());
  EXPECT_EQ(error_reading(missing_pkl),
            missing_pkl.string() + ": no <archive>/data.pkl in the zip archive; not a torch.save checkpoint");

  ZipBuilder no_storage = ZipBuilder::copy_of(zip);
  no_storage.remove("full/data/9");
  const auto missing_storage = scratch.write("no_storage.pth", no_storage.build());
  EXPECT_EQ(error_reading(missing_storage),
            missing_storage.string() + ": key 'views.base': storage 'full/data/9' is missing");

  ZipBuilder short_storage = ZipBuilder::copy_of(zip);
  short_storage.find("full/data/9")->data.resize(116);
  const auto short_path = scratch.write("short_storage.pth", short_storage.build());
  EXPECT_EQ(error_reading(short_path), short_path.string() +
                                           ": key 'views.base': storage 'full/data/9' holds 116 bytes, expected 30 "
                                           "float32 elements (120 bytes)");

  ZipBuilder deflated = ZipBuilder::copy_of(zip);
  deflated.find("full/data.pkl")->method = 8;
  const auto deflated_path = scratch.write("deflated.pth", deflated.build());
  EXPECT_EQ(error_reading(deflated_path), deflated_path.string() +
                                              ": entry 'full/data.pkl' is compressed with method 8 (deflate); only "
                                              "stored (uncompressed) entries are supported");
}

TEST(Checkpoint, HandBuiltPthErrors) {
  const ScratchDir scratch;
  const Bytes four = floats({1, 2, 3, 4});

  const auto ok = scratch.write("ok.pth", pth(one_tensor_pickle("FloatStorage", 4, 1, 2, 2), {{"0", four}}));
  EXPECT_EQ(read_checkpoint(ok).tensor("w").as_float(), (std::vector<float>{2, 4}));

  const auto past = scratch.write("past.pth", pth(one_tensor_pickle("FloatStorage", 4, 2, 2, 2), {{"0", four}}));
  EXPECT_EQ(error_reading(past), past.string() +
                                     ": key 'w': view (offset 2, size [2], stride [2]) reaches past its storage "
                                     "'archive/data/0' of 4 elements (truncated storage?)");

  const auto overlap = scratch.write("overlap.pth", pth(one_tensor_pickle("FloatStorage", 4, 0, 6, 0), {{"0", four}}));
  EXPECT_EQ(error_reading(overlap), overlap.string() +
                                        ": key 'w' has 6 elements but its storage 'archive/data/0' holds 4 "
                                        "(overlapping or expanded views are not supported)");

  const auto dtype = scratch.write("double.pth", pth(one_tensor_pickle("DoubleStorage", 2, 0, 2, 1), {{"0", four}}));
  EXPECT_EQ(error_reading(dtype), dtype.string() +
                                      ": key 'w' has unsupported storage type torch.DoubleStorage; expected "
                                      "FloatStorage, HalfStorage or LongStorage");

  PickleBuilder bad_op;
  bad_op.proto().op('}').str("w").op('I');
  const auto opcode = scratch.write("opcode.pth", pth(bad_op.stop()));
  EXPECT_EQ(error_reading(opcode),
            opcode.string() + ": archive/data.pkl: unsupported pickle opcode 0x49 ('I') at offset 9");

  PickleBuilder list;
  list.proto().op(']');
  const auto not_dict = scratch.write("list.pth", pth(list.stop()));
  EXPECT_EQ(error_reading(not_dict), not_dict.string() + ": the pickled object is a list, expected a dict");

  const auto not_zip = scratch.write("text.pth", bytes_of("this is not a checkpoint at all, just text"));
  EXPECT_EQ(error_reading(not_zip), not_zip.string() + ": not a zip archive (no end-of-central-directory record)");

  const auto legacy = scratch.write("legacy.pth", Bytes{0x80, 0x02, 0x8a, 0x0a, 0x6c, 0xfc, 0x9c, 0x46});
  EXPECT_EQ(error_reading(legacy), legacy.string() +
                                       ": legacy (PyTorch < 1.6) torch.save format is not supported; re-save it "
                                       "with a newer PyTorch");

  const auto empty_path = scratch.write("empty.pth", pth(PickleBuilder().proto().op('}').stop()));
  const Checkpoint empty = read_checkpoint(empty_path);
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_EQ(error_of([&] { empty.tensor("x"); }),
            empty_path.string() + ": no tensor 'x': the checkpoint holds no tensors");
}

// The bundled models name only allowed globals (argparse.Namespace among them, under "args").
TEST(Checkpoint, BundledModelsLoad) {
  for (const char* name : {"detector.pth", "associator.pth"}) {
    const Checkpoint ck = read_checkpoint(std::filesystem::path(ODAM_SOURCE_DIR) / "assets" / name);
    EXPECT_GT(ck.size(), 50u) << name;
  }
}

// The issue's reproduction: the bundled detector with an extra root entry "evil": os.system(...).
TEST(Checkpoint, RefusesADangerousGlobalInTheBundledDetector) {
  const auto zip = io::ZipArchive::open(std::filesystem::path(ODAM_SOURCE_DIR) / "assets/detector.pth");
  PickleBuilder evil;
  evil.str("evil").global("os", "system").str("touch PWNED").op(0x85).op('R');
  std::size_t at = 0;
  const ScratchDir scratch;
  const auto path = scratch.write("evil.pth", with_root_entry(zip, evil, &at).build());
  at += 9;  // after BINUNICODE "evil"
  std::string pkl;
  for (const auto& e : zip.entries())
    if (e.name.ends_with("/data.pkl")) pkl = e.name;
  EXPECT_EQ(error_reading(path), path.string() + ": " + pkl + ": GLOBAL at offset " + std::to_string(at) +
                                     ": refuses the global os.system in entry 'evil'; a checkpoint may name only "
                                     "torch's storages, tensor rebuilds, dtypes and device, collections.OrderedDict "
                                     "and argparse.Namespace");
}

Bytes safetensors(const std::string& header, const Bytes& data) {
  Bytes b;
  put_le(b, header.size(), 8);
  b.insert(b.end(), header.begin(), header.end());
  b.insert(b.end(), data.begin(), data.end());
  return b;
}

TEST(Checkpoint, SafetensorsErrors) {
  const ScratchDir scratch;
  const Bytes eight = floats({1, 2});
  const auto write = [&](const std::string& name, const Bytes& b) { return scratch.write(name, b); };

  const auto ok =
      write("ok.safetensors", safetensors(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", eight));
  EXPECT_EQ(read_checkpoint(ok).tensor("a").as_float(), (std::vector<float>{1, 2}));

  const auto cut = write("cut.safetensors", safetensors(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})",
                                                        Bytes(eight.begin(), eight.begin() + 6)));
  EXPECT_EQ(error_reading(cut),
            cut.string() + ": key 'a': data_offsets [0,8] lie outside the 6 data bytes (truncated file?)");

  const auto shape =
      write("shape.safetensors", safetensors(R"({"a":{"dtype":"F32","shape":[3],"data_offsets":[0,8]}})", eight));
  EXPECT_EQ(error_reading(shape),
            shape.string() + ": key 'a': data_offsets [0,8] hold 8 bytes, but shape [3] of float32 needs 12");

  const auto bf16 =
      write("bf16.safetensors", safetensors(R"({"a":{"dtype":"BF16","shape":[4],"data_offsets":[0,8]}})", eight));
  EXPECT_EQ(error_reading(bf16), bf16.string() + ": key 'a' has unsupported dtype BF16; expected F32, F16 or I64");

  const auto json = write("json.safetensors", safetensors(R"({"a":)", eight));
  EXPECT_EQ(error_reading(json).rfind(json.string() + ": safetensors header: not valid JSON: ", 0), 0u);

  Bytes huge;
  put_le(huge, 1000, 8);
  const auto header = write("header.safetensors", huge);
  EXPECT_EQ(error_reading(header),
            header.string() + ": safetensors header of 1000 bytes runs past the end of the file (8 bytes)");
  const auto tiny = write("tiny.safetensors", {1, 2});
  EXPECT_EQ(error_reading(tiny), tiny.string() + ": not a safetensors file (shorter than its 8-byte header length)");
}

// An empty tensor, alone in a file with no data bytes: its values are copied from nowhere.
TEST(Checkpoint, SafetensorsEmptyTensor) {
  const ScratchDir scratch;
  const auto path = scratch.write("empty.safetensors",
                                  safetensors(R"({"e":{"dtype":"F32","shape":[0,4],"data_offsets":[0,0]}})", {}));
  const Checkpoint ck = read_checkpoint(path);
  EXPECT_EQ(ck.tensor("e").shape(), (std::vector<std::int64_t>{0, 4}));
  EXPECT_TRUE(ck.tensor("e").f32().empty());
}

// The issue's header: a shape nested 100,000 deep, which overflowed the stack.
TEST(Checkpoint, SafetensorsDeepNestingIsRefused) {
  const ScratchDir scratch;
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const auto header = [](const std::string& shape) {
    return safetensors(R"({"w":{"dtype":"F32","shape":)" + shape + R"(,"data_offsets":[0,64]}})", Bytes(64));
  };
  const auto path = scratch.write("deep.safetensors", header(deep));
  EXPECT_EQ(error_reading(path), path.string() + ": safetensors header: JSON nests deeper than 100 levels");
  // 100 levels in all are fine (the header object is the first).
  const std::string ok = std::string(98, '[') + std::string(98, ']');
  const auto shallow = scratch.write("shallow.safetensors", header(ok));
  EXPECT_NE(error_reading(shallow).find("key 'w': shape [[[["), std::string::npos);
}

// Every prefix and every byte flip of the real files reads or fails with Error; so does
// every byte flip of a torch pickle repacked with a valid CRC, which reaches the checks on
// storages, offsets, sizes and strides.
TEST(Checkpoint, EveryTruncationAndByteFlipFailsCleanly) {
  ODAM_REQUIRE_IO_FIXTURES();
  const ScratchDir scratch;
  const auto read = [&](const std::string& name, const Bytes& bytes) {
    try {
      read_checkpoint(scratch.write(name, bytes));
    } catch (const Error&) {
    }
  };
  for (const char* name : {"plain.pth", "tensors.safetensors"}) {
    const Bytes original = io::read_file(io_fixtures() / name);
    for (std::size_t n = 0; n < original.size(); ++n) read(name, Bytes(original.begin(), original.begin() + n));
    for (std::size_t i = 0; i < original.size(); ++i) {
      Bytes bytes = original;
      bytes[i] ^= 0xff;
      read(name, bytes);
    }
  }
  ZipBuilder repacked = ZipBuilder::copy_of(io::ZipArchive::open(io_fixtures() / "full.pth"));
  Bytes& pkl = repacked.find("full/data.pkl")->data;
  for (std::size_t i = 0; i < pkl.size(); ++i)
    for (const std::uint8_t mask : {0x01, 0xff}) {
      pkl[i] ^= mask;
      read("repacked.pth", repacked.build());
      pkl[i] ^= mask;
    }
}

}  // namespace
}  // namespace odam::test
