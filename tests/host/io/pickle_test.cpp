#include "host/io/pickle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "host/core/error.h"
#include "host/io/zip_archive.h"
#include "tests/host/io/builders.h"

namespace odam::test {
namespace {

namespace pickle = io::pickle;

std::string error_of(const Bytes& bytes) {
  try {
    pickle::load(bytes, "t.pkl");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Pickle, ScalarsStringsAndContainers) {
  PickleBuilder p;
  p.proto().op(0x95).le(0, 8);  // an empty FRAME
  p.op('}').op('q').op(0).op('(');
  p.str("none").op('N');
  p.str("flags").op('(').op(0x88).op(0x89).op('l');
  p.op(0x8c).op(4).raw({'i', 'n', 't', 's'});  // SHORT_BINUNICODE
  p.op(']').op('(');
  p.op('J').le(static_cast<std::uint32_t>(-5), 4);
  p.int1(200).op('M').le(60000, 2);
  p.op(0x8a).op(6).le(static_cast<std::uint64_t>(-(std::int64_t{1} << 40)), 6);  // LONG1 -2^40
  p.op(0x8a).op(0);                                                              // LONG1 0
  p.op(0x8a).op(8).le(0x7fffffffffffffffull, 8);
  p.op('e');
  p.str("float").op('G').raw({0x3f, 0x1a, 0x36, 0xe2, 0xeb, 0x1c, 0x43, 0x2d});  // 1e-4, big-endian
  p.str("tuples").int1(1).op(0x85).int1(1).int1(2).op(0x86).int1(1).int1(2).int1(3).op(0x87).op(0x87);
  p.op(0x94).op('r').le(1000, 4);      // MEMOIZE (as memo 1) and LONG_BINPUT 1000
  p.str("again").op('j').le(1000, 4);  // LONG_BINGET of the tuple of tuples
  p.str("memo").op('h').op(1);
  p.str("empty").op(')');
  p.str("bin").op('(').op('U').op(2).raw({'h', 'i'}).op('T').le(2, 4).raw({'y', 'o'}).op('C').op(1).op(0xff).op('t');
  p.str("global").op('X').le(5, 4).raw({'t', 'o', 'r', 'c', 'h'}).op('X').le(7, 4);
  p.raw({'f', 'l', 'o', 'a', 't', '1', '6'}).op(0x93);
  p.op('u');
  const pickle::ValuePtr v = pickle::load(p.stop(), "t.pkl");

  const auto& d = v->as_dict();
  ASSERT_EQ(d.items.size(), 10u);
  EXPECT_EQ(d.items[0].first->as_str(), "none");  // insertion order
  EXPECT_TRUE(v->find("none")->is_none());
  const auto& flags = v->find("flags")->items();
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_TRUE(flags[0]->as_bool());
  EXPECT_FALSE(flags[1]->as_bool());
  std::vector<std::int64_t> ints;
  for (const auto& i : v->find("ints")->items()) ints.push_back(i->as_int());
  EXPECT_EQ(ints, (std::vector<std::int64_t>{-5, 200, 60000, -(std::int64_t{1} << 40), 0, INT64_MAX}));
  EXPECT_EQ(v->find("float")->as_float(), 1e-4);
  const auto& tuples = v->find("tuples")->items();
  ASSERT_EQ(tuples.size(), 3u);
  EXPECT_EQ(tuples[0]->items().size(), 1u);
  EXPECT_EQ(tuples[1]->items()[1]->as_int(), 2);
  EXPECT_EQ(tuples[2]->items()[2]->as_int(), 3);
  EXPECT_EQ(v->find("again"), v->find("tuples"));  // the memo shares, it does not copy
  EXPECT_EQ(v->find("memo"), v->find("tuples"));
  EXPECT_TRUE(v->find("empty")->items().empty());
  const auto& bin = v->find("bin")->items();
  EXPECT_EQ(bin[0]->as_str(), "hi");
  EXPECT_EQ(bin[1]->as_str(), "yo");
  EXPECT_EQ(bin[2]->get_if<pickle::Bytes>()->data, "\xff");
  const auto* g = v->find("global")->get_if<pickle::Global>();
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->module + "." + g->name, "torch.float16");
}

TEST(Pickle, AllowedClassesBecomeOpaqueObjects) {
  // argparse.Namespace(lr=1e-4, name='x') and torch.device('cpu'), as protocol 2 writes them.
  PickleBuilder p;
  p.proto().op('(').str("args").global("argparse", "Namespace").op(')').op(0x81);
  p.op('}').op('(').str("name").str("x").str("n").int1(3).op('u').op('b');
  p.str("device").global("torch", "device").str("cpu").op(0x85).op('R').op('d');
  const pickle::ValuePtr v = pickle::load(p.stop(), "t.pkl");
  const auto& args = v->find("args")->as_object();
  EXPECT_EQ(args.type.module, "argparse");
  EXPECT_EQ(args.type.name, "Namespace");
  EXPECT_EQ(args.state->find("name")->as_str(), "x");
  EXPECT_EQ(args.state->find("n")->as_int(), 3);
  const auto& device = v->find("device")->as_object();
  EXPECT_EQ(device.type.name, "device");
  ASSERT_EQ(device.args.size(), 1u);
  EXPECT_EQ(device.args[0]->as_str(), "cpu");
}

// A global outside the allow-list fails the load at the GLOBAL or STACK_GLOBAL that names it, so
// it is never called, built or kept; the message names the global and the entry it sits in.
TEST(Pickle, RefusesEveryGlobalOutsideTheAllowList) {
  const std::string rule =
      "; a checkpoint may name only torch's storages, tensor rebuilds, dtypes and device, "
      "collections.OrderedDict and argparse.Namespace";
  for (const auto& [module, name] : std::vector<std::pair<std::string, std::string>>{
           {"os", "system"}, {"posix", "system"}, {"builtins", "eval"}, {"subprocess", "Popen"}}) {
    const std::string global = module + "." + name;
    SCOPED_TRACE(global);
    // The whole pickle is the call: os.system('touch PWNED').
    PickleBuilder root;
    root.proto().global(module, name).str("touch PWNED").op(0x85).op('R');
    EXPECT_EQ(error_of(root.stop()), "t.pkl: GLOBAL at offset 2: refuses the global " + global + " at the root" + rule);

    // {"model": {}, "evil": <call>} as SETITEMS writes it; 24 is the GLOBAL's offset.
    PickleBuilder entry;
    entry.proto().op('}').op('(').str("model").op('}').str("evil").global(module, name).str("x").op(0x85).op('R');
    EXPECT_EQ(error_of(entry.op('u').stop()),
              "t.pkl: GLOBAL at offset 24: refuses the global " + global + " in entry 'evil'" + rule);

    // {"evil": <call>} with one SETITEM, the form the reproduction appends.
    PickleBuilder single;
    single.proto().op('}').str("evil").global(module, name).str("x").op(0x85).op('R');
    EXPECT_EQ(error_of(single.op('s').stop()),
              "t.pkl: GLOBAL at offset 12: refuses the global " + global + " in entry 'evil'" + rule);

    // Deep inside: {"epoch": 1, "extra": OrderedDict(b=[1, <call>])}, by STACK_GLOBAL.
    PickleBuilder nested;
    nested.proto().op('}').op('(').str("epoch").int1(1).str("extra");
    nested.global("collections", "OrderedDict").op(')').op('R').op('(').str("b").op(']').op('(').int1(1);
    const std::size_t at = nested.b.size() + 2 * 5 + module.size() + name.size();  // after both BINUNICODEs
    nested.str(module).str(name).op(0x93).str("x").op(0x85).op('R').op('e').op('u').op('u');
    EXPECT_EQ(error_of(nested.stop()), "t.pkl: STACK_GLOBAL at offset " + std::to_string(at) + ": refuses the global " +
                                           global + " in entry 'extra.b'" + rule);

    // Not even as an inert name (a storage type, a class that is only built).
    PickleBuilder as_type;
    as_type.proto().op('}').str("s").op('(').str("storage").global(module, name);
    EXPECT_NE(error_of(as_type.stop()).find("refuses the global " + global + " in entry 's'"), std::string::npos);
  }
}

TEST(Pickle, TensorRebuildsAndOrderedDicts) {
  PickleBuilder p;
  p.proto().global("collections", "OrderedDict").op(')').op('R').op('(');
  p.str("w").tensor1d("FloatStorage", "0", 10, 2, 4, 2);
  p.str("p").global("torch._utils", "_rebuild_parameter").tensor1d("HalfStorage", "1", 3, 0, 3, 1);
  p.op(0x88).op(')').op(0x87).op('R');
  p.op('u').op('}').str("_metadata").op('N').op('s').op('b');  // attributes, as state_dict() has
  const pickle::ValuePtr v = pickle::load(p.stop(), "t.pkl");
  const auto& w = v->find("w")->as_tensor();
  EXPECT_EQ(w.storage->type, "FloatStorage");
  EXPECT_EQ(w.storage->key, "0");
  EXPECT_EQ(w.storage->location, "cpu");
  EXPECT_EQ(w.storage->numel, 10);
  EXPECT_EQ(w.offset, 2);
  EXPECT_EQ(w.size, std::vector<std::int64_t>{4});
  EXPECT_EQ(w.stride, std::vector<std::int64_t>{2});
  EXPECT_FALSE(w.requires_grad);
  const auto& param = v->find("p")->as_tensor();
  EXPECT_EQ(param.storage->type, "HalfStorage");
  EXPECT_TRUE(param.requires_grad);
  EXPECT_TRUE(v->as_dict().state->find("_metadata")->is_none());
}

TEST(Pickle, UnsupportedOpcodeNamesByteAndOffset) {
  PickleBuilder p;
  p.proto().op('I').raw({'1', '\n'});  // INT (protocol 0 text)
  EXPECT_EQ(error_of(p.stop()), "t.pkl: unsupported pickle opcode 0x49 ('I') at offset 2");
  PickleBuilder q;
  q.proto().op(0xfe);
  EXPECT_EQ(error_of(q.stop()), "t.pkl: unsupported pickle opcode 0xfe at offset 2");
}

TEST(Pickle, MalformedStreamsFailWithOffsets) {
  EXPECT_EQ(error_of(PickleBuilder().proto().op('N').b), "t.pkl: pickle ends at offset 3 without STOP");
  EXPECT_EQ(error_of(PickleBuilder().proto().op('X').le(100, 4).raw({'a'}).b),
            "t.pkl: BINUNICODE at offset 2: needs 100 bytes of argument, but the pickle ends after 1");
  EXPECT_EQ(error_of(PickleBuilder().proto().op('a').stop()),
            "t.pkl: APPEND at offset 2: there is no value on the stack");
  EXPECT_EQ(error_of(PickleBuilder().proto().op('h').op(9).stop()),
            "t.pkl: BINGET at offset 2: memo entry 9 was never stored");
  EXPECT_EQ(error_of(PickleBuilder().proto().op('N').op('N').stop()),
            "t.pkl: STOP at offset 4: the stack holds 2 values and 0 marks, expected exactly one value");
  EXPECT_EQ(error_of(PickleBuilder().proto().op('N').op('.').op('N').b),
            "t.pkl: STOP at offset 3: 1 trailing bytes after the end of the pickle");
  EXPECT_EQ(error_of(PickleBuilder().proto().op('(').op('N').op('t').op('N').op('a').stop()),
            "t.pkl: APPEND at offset 6: appends to a tuple, expected a list");
  EXPECT_EQ(error_of(PickleBuilder().proto().op('N').op(')').op('R').stop()),
            "t.pkl: REDUCE at offset 4: the callable is None, expected a class or function (GLOBAL)");
  EXPECT_EQ(error_of(PickleBuilder().proto().op(0x8a).op(9).le(0, 8).le(0, 1).stop()),
            "t.pkl: LONG1 at offset 2: integer of 9 bytes does not fit in 64 bits");
  EXPECT_EQ(error_of(PickleBuilder().proto().op('(').str("file").op('t').op('Q').stop()),
            "t.pkl: BINPERSID at offset 13: unsupported persistent id (a tuple); expected ('storage', type, key, "
            "location, numel)");
}

TEST(Pickle, RejectsRecursionAndDeepNesting) {
  // l = []; l.append(l)
  EXPECT_EQ(error_of(PickleBuilder().proto().op(']').op('q').op(0).op('h').op(0).op('a').stop()),
            "t.pkl: APPEND at offset 7: puts a list inside itself (recursive structures are not supported)");
  // a = []; b = [a]; a.append(b)
  EXPECT_EQ(error_of(PickleBuilder().proto().op(']').op('q').op(0).op(']').op('h').op(0).op('a').op('a').stop()),
            "t.pkl: APPEND at offset 9: modifies a list that is already inside another value (recursive "
            "structures are not supported)");
  PickleBuilder deep;
  deep.proto();
  for (int i = 0; i < 250; ++i) deep.op(']');
  for (int i = 0; i < 249; ++i) deep.op('a');
  const std::string e = error_of(deep.stop());
  EXPECT_NE(e.find("values nest deeper than 200 levels"), std::string::npos) << e;
}

// Every prefix and every byte flip of a real torch pickle loads or fails with Error.
TEST(Pickle, EveryTruncationAndByteFlipOfATorchPickleFailsCleanly) {
  ODAM_REQUIRE_IO_FIXTURES();
  const auto zip = io::ZipArchive::open(io_fixtures() / "full.pth");
  const auto pkl = zip.read("full/data.pkl");
  const Bytes original(pkl.begin(), pkl.end());
  EXPECT_NO_THROW(pickle::load(original, "full.pkl"));
  auto load = [](const Bytes& bytes) {
    try {
      pickle::load(bytes, "fuzz.pkl");
    } catch (const Error&) {
    }
  };
  for (std::size_t n = 0; n < original.size(); ++n) load(Bytes(original.begin(), original.begin() + n));
  for (std::size_t i = 0; i < original.size(); ++i)
    for (const std::uint8_t mask : {0x01, 0x80, 0xff}) {
      Bytes bytes = original;
      bytes[i] ^= mask;
      load(bytes);
    }
}

}  // namespace
}  // namespace odam::test
