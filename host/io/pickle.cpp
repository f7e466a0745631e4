#include "host/io/pickle.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <iterator>

#include "host/core/error.h"

namespace odam::io::pickle {
namespace {

// Deep enough for any checkpoint; bounded so that destroying a hostile pickle's values cannot
// exhaust the stack.
constexpr int kMaxDepth = 200;

const char* opcode_name(std::uint8_t op) {
  switch (op) {
    case '(': return "MARK";
    case '.': return "STOP";
    case '0': return "POP";
    case '1': return "POP_MARK";
    case 'J': return "BININT";
    case 'K': return "BININT1";
    case 'M': return "BININT2";
    case 'N': return "NONE";
    case 'Q': return "BINPERSID";
    case 'R': return "REDUCE";
    case 'T': return "BINSTRING";
    case 'U': return "SHORT_BINSTRING";
    case 'X': return "BINUNICODE";
    case 'B': return "BINBYTES";
    case 'C': return "SHORT_BINBYTES";
    case 'G': return "BINFLOAT";
    case 'a': return "APPEND";
    case 'b': return "BUILD";
    case 'c': return "GLOBAL";
    case 'd': return "DICT";
    case '}': return "EMPTY_DICT";
    case 'e': return "APPENDS";
    case 'h': return "BINGET";
    case 'j': return "LONG_BINGET";
    case 'l': return "LIST";
    case ']': return "EMPTY_LIST";
    case 'q': return "BINPUT";
    case 'r': return "LONG_BINPUT";
    case 's': return "SETITEM";
    case 't': return "TUPLE";
    case ')': return "EMPTY_TUPLE";
    case 'u': return "SETITEMS";
    case 0x80: return "PROTO";
    case 0x81: return "NEWOBJ";
    case 0x85: return "TUPLE1";
    case 0x86: return "TUPLE2";
    case 0x87: return "TUPLE3";
    case 0x88: return "NEWTRUE";
    case 0x89: return "NEWFALSE";
    case 0x8a: return "LONG1";
    case 0x8c: return "SHORT_BINUNICODE";
    case 0x93: return "STACK_GLOBAL";
    case 0x94: return "MEMOIZE";
    case 0x95: return "FRAME";
    default: return nullptr;
  }
}

// The only globals a checkpoint may name: torch's storage classes, tensor rebuilds, dtypes and
// device, collections.OrderedDict, and the argparse.Namespace that training scripts save as
// `args`. Everything else (os.system, builtins.eval, ...) is refused where it is named, so that a
// file naming it never loads, even though nothing here would ever call it.
bool allowed_global(std::string_view module, std::string_view name) {
  static constexpr std::string_view torch_names[] = {
      "FloatStorage", "HalfStorage", "DoubleStorage", "BFloat16Storage", "LongStorage", "IntStorage",
      "ShortStorage", "CharStorage", "ByteStorage",   "BoolStorage",     "float32",     "float16",
      "float64",      "bfloat16",    "int64",         "int32",           "int16",       "int8",
      "uint8",        "bool",        "device"};
  static constexpr std::string_view rebuilds[] = {"_rebuild_tensor_v2", "_rebuild_parameter",
                                                  "_rebuild_parameter_with_state"};
  const auto in = [&](const auto& names) {
    return std::find(std::begin(names), std::end(names), name) != std::end(names);
  };
  return (module == "torch" && in(torch_names)) || (module == "torch._utils" && in(rebuilds)) ||
         (module == "collections" && name == "OrderedDict") || (module == "argparse" && name == "Namespace");
}

}  // namespace

const char* Value::describe() const {
  static constexpr const char* names[] = {"None",      "a bool",    "an int",  "a float", "a str",
                                          "bytes",     "a list",    "a tuple", "a dict",  "a global",
                                          "an object", "a storage", "a tensor"};
  static_assert(std::size(names) == std::variant_size_v<Data>);
  return names[data_.index()];
}

namespace {
template <class T>
const T& expect_kind(const Value& v, const T* p, const char* want) {
  if (!p) throw Error(std::string("pickled value is ") + v.describe() + ", expected " + want);
  return *p;
}
}  // namespace

bool Value::as_bool() const { return expect_kind(*this, get_if<bool>(), "a bool"); }
std::int64_t Value::as_int() const { return expect_kind(*this, get_if<std::int64_t>(), "an int"); }
double Value::as_float() const {
  if (const auto* i = get_if<std::int64_t>()) return static_cast<double>(*i);
  return expect_kind(*this, get_if<double>(), "a float");
}
const std::string& Value::as_str() const { return expect_kind(*this, get_if<String>(), "a str").text; }
const std::vector<ValuePtr>& Value::items() const {
  if (const auto* t = get_if<Tuple>()) return t->items;
  return expect_kind(*this, get_if<List>(), "a list or tuple").items;
}
const Dict& Value::as_dict() const { return expect_kind(*this, get_if<Dict>(), "a dict"); }
const Object& Value::as_object() const { return expect_kind(*this, get_if<Object>(), "an object"); }
const TensorRef& Value::as_tensor() const { return expect_kind(*this, get_if<TensorRef>(), "a tensor"); }

const Value* Value::find(std::string_view key) const {
  const Dict& d = as_dict();
  const auto it = d.by_name.find(std::string(key));
  return it == d.by_name.end() ? nullptr : d.items[it->second].second.get();
}

class Unpickler {
 public:
  Unpickler(std::span<const std::uint8_t> bytes, const std::string& label) : bytes_(bytes), label_(label) {}

  ValuePtr run() {
    while (pos_ < bytes_.size()) {
      op_at_ = pos_;
      op_ = bytes_[pos_++];
      if (op_ == '.') return stop();
      step();
    }
    throw Error(label_ + ": pickle ends at offset " + std::to_string(bytes_.size()) + " without STOP");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    const char* name = opcode_name(op_);
    throw Error(label_ + ": " + (name ? name : "opcode") + " at offset " + std::to_string(op_at_) + ": " + what);
  }

  std::span<const std::uint8_t> take(std::uint64_t n) {
    if (n > bytes_.size() - pos_)
      fail("needs " + std::to_string(n) + " bytes of argument, but the pickle ends after " +
           std::to_string(bytes_.size() - pos_));
    const auto s = bytes_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  std::uint64_t le(int n) {
    const auto s = take(static_cast<std::uint64_t>(n));
    std::uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = (v << 8) | s[static_cast<std::size_t>(i)];
    return v;
  }
  std::string text(std::uint64_t n) {
    const auto s = take(n);
    return {reinterpret_cast<const char*>(s.data()), s.size()};
  }
  std::string line() {
    const auto rest = bytes_.subspan(pos_);
    const auto nl = std::find(rest.begin(), rest.end(), std::uint8_t{'\n'});
    if (nl == rest.end()) fail("the name is not terminated by a newline");
    std::string s(reinterpret_cast<const char*>(rest.data()), static_cast<std::size_t>(nl - rest.begin()));
    pos_ += s.size() + 1;
    return s;
  }

  void push(Value::Data d) { stack_.push_back(std::make_shared<Value>(std::move(d))); }
  // As in Python, the values below the innermost MARK are out of reach until it is popped.
  ValuePtr& top(const char* want) {
    if (stack_.size() <= (marks_.empty() ? 0 : marks_.back()))
      fail("there is no " + std::string(want) + " on the stack");
    return stack_.back();
  }
  ValuePtr pop() {
    ValuePtr v = std::move(top("value"));
    stack_.pop_back();
    return v;
  }
  std::vector<ValuePtr> pop_mark() {
    if (marks_.empty()) fail("there is no MARK");
    std::vector<ValuePtr> items(std::make_move_iterator(stack_.begin() + static_cast<std::ptrdiff_t>(marks_.back())),
                                std::make_move_iterator(stack_.end()));
    stack_.resize(marks_.back());
    marks_.pop_back();
    return items;
  }
  std::vector<ValuePtr> pop_n(std::size_t n) {
    std::vector<ValuePtr> items(n);
    for (std::size_t i = n; i-- > 0;) items[i] = pop();
    return items;
  }
  // The value below the arguments of APPEND, SETITEM or BUILD, which must still be open:
  // values are only filled in before they are placed anywhere, which rules out cycles.
  Value& target(const char* want) {
    Value& t = *top(want);
    if (t.contained_)
      fail(std::string("modifies ") + t.describe() +
           " that is already inside another value (recursive structures are not supported)");
    return t;
  }
  void adopt(Value& parent, Value& child) {
    if (&parent == &child)
      fail(std::string("puts ") + child.describe() + " inside itself (recursive structures are not supported)");
    child.contained_ = true;
    parent.depth_ = std::max(parent.depth_, child.depth_ + 1);
    if (parent.depth_ > kMaxDepth) fail("values nest deeper than " + std::to_string(kMaxDepth) + " levels");
  }
  void push_container(Value::Data d, const std::vector<ValuePtr>& children) {
    auto v = std::make_shared<Value>(std::move(d));
    for (const auto& c : children) adopt(*v, *c);
    stack_.push_back(std::move(v));
  }

  void set_item(Value& dict_value, ValuePtr key, ValuePtr value) {
    auto* d = std::get_if<Dict>(&dict_value.data_);
    if (!d) fail(std::string("sets an item on ") + dict_value.describe() + ", expected a dict");
    adopt(dict_value, *key);
    adopt(dict_value, *value);
    // As in Python, a repeated key keeps its first position and takes the last value.
    if (const auto* s = key->get_if<String>()) {
      const auto [it, inserted] = d->by_name.emplace(s->text, d->items.size());
      if (!inserted) {
        d->items[it->second].second = std::move(value);
        return;
      }
    }
    d->items.emplace_back(std::move(key), std::move(value));
  }
  void append(Value& list_value, ValuePtr item) {
    auto* l = std::get_if<List>(&list_value.data_);
    if (!l) fail(std::string("appends to ") + list_value.describe() + ", expected a list");
    adopt(list_value, *item);
    l->items.push_back(std::move(item));
  }

  // The str keys of the dicts being filled, outermost first ("extra.b"), or empty at the root:
  // a key is open when it is the last value of its stretch of the stack (its value is not begun)
  // or the last but one with a MARK after it (its value is still being filled). The stretches
  // are split by the marks; a key belongs to the dict just below its MARK (SETITEMS), or, with
  // no MARK between them, to the dict just before it (SETITEM).
  std::string open_entry() const {
    std::string path;
    std::size_t m = 0;  // marks_[m] is the first mark after position i
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      while (m < marks_.size() && marks_[m] <= i) ++m;
      const auto* key = stack_[i]->get_if<String>();
      if (!key) continue;
      const std::size_t begin = m == 0 ? 0 : marks_[m - 1];
      const bool marked_after = m < marks_.size();
      const std::size_t end = marked_after ? marks_[m] : stack_.size();
      const bool open = i + 1 == end || (i + 2 == end && marked_after);
      const bool setitems = begin > 0 && (i - begin) % 2 == 0 && stack_[begin - 1]->get_if<Dict>();
      const bool setitem = i > begin && stack_[i - 1]->get_if<Dict>();
      if (open && (setitems || setitem)) path += (path.empty() ? "" : ".") + key->text;
    }
    return path;
  }
  void push_global(std::string module, std::string name) {
    if (!allowed_global(module, name)) {
      const std::string entry = open_entry();
      const std::string where = entry.empty() ? " at the root" : " in entry '" + entry + "'";
      fail("refuses the global " + module + "." + name + where +
           "; a checkpoint may name only torch's storages, tensor rebuilds, dtypes and device, "
           "collections.OrderedDict and argparse.Namespace");
    }
    push(Global{std::move(module), std::move(name)});
  }

  const Global& global_of(const Value& v, const char* role) {
    const auto* g = v.get_if<Global>();
    if (!g) fail(std::string(role) + " is " + v.describe() + ", expected a class or function (GLOBAL)");
    return *g;
  }
  const std::vector<ValuePtr>& tuple_of(const Value& v, const char* role) {
    const auto* t = v.get_if<Tuple>();
    if (!t) fail(std::string(role) + " is " + v.describe() + ", expected a tuple");
    return t->items;
  }
  std::int64_t int_of(const Value& v, const char* role) {
    const auto* i = v.get_if<std::int64_t>();
    if (!i) fail(std::string(role) + " is " + v.describe() + ", expected an int");
    return *i;
  }
  std::vector<std::int64_t> ints_of(const Value& v, const char* role) {
    std::vector<std::int64_t> out;
    for (const auto& item : tuple_of(v, role)) out.push_back(int_of(*item, role));
    return out;
  }

  TensorRef rebuild_tensor(const std::vector<ValuePtr>& args) {
    if (args.size() != 6 && args.size() != 7)
      fail("_rebuild_tensor_v2 takes (storage, offset, size, stride, requires_grad, backward_hooks[, metadata]), got " +
           std::to_string(args.size()) + " arguments");
    const auto* storage = args[0]->get_if<Storage>();
    if (!storage) fail(std::string("_rebuild_tensor_v2's storage is ") + args[0]->describe() + ", expected a storage");
    const auto* requires_grad = args[4]->get_if<bool>();
    if (!requires_grad)
      fail(std::string("_rebuild_tensor_v2's requires_grad is ") + args[4]->describe() + ", expected a bool");
    TensorRef t{std::make_shared<const Storage>(*storage), int_of(*args[1], "the storage offset"),
                ints_of(*args[2], "the size"), ints_of(*args[3], "the stride"), *requires_grad};
    if (t.size.size() != t.stride.size())
      fail("the tensor has " + std::to_string(t.size.size()) + " sizes but " + std::to_string(t.stride.size()) +
           " strides");
    return t;
  }
  TensorRef rebuild_parameter(const std::vector<ValuePtr>& args, const std::string& name) {
    if (args.size() < 2 || !args[0]->get_if<TensorRef>() || !args[1]->get_if<bool>())
      fail(name + " takes (tensor, requires_grad, ...)");
    TensorRef t = *args[0]->get_if<TensorRef>();
    t.requires_grad = *args[1]->get_if<bool>();
    return t;
  }
  void reduce(const Global& g, ValuePtr args_value) {
    const auto& args = tuple_of(*args_value, "the argument list");
    if (g.module == "collections" && g.name == "OrderedDict") {
      if (!args.empty()) fail("collections.OrderedDict is called with arguments; only OrderedDict() is supported");
      push(Dict{});
    } else if (g.module == "torch._utils" && g.name == "_rebuild_tensor_v2") {
      push(rebuild_tensor(args));
    } else if (g.module == "torch._utils" &&
               (g.name == "_rebuild_parameter" || g.name == "_rebuild_parameter_with_state")) {
      push(rebuild_parameter(args, g.name));
    } else {
      push_container(Object{g, args, nullptr}, args);
    }
  }

  Storage persistent_load(const Value& pid) {
    const auto* t = pid.get_if<Tuple>();
    const auto* tag = t && !t->items.empty() ? t->items[0]->get_if<String>() : nullptr;
    if (!tag || tag->text != "storage" || t->items.size() != 5)
      fail("unsupported persistent id (" + std::string(pid.describe()) +
           "); expected ('storage', type, key, location, numel)");
    const auto& type = global_of(*t->items[1], "the storage type");
    const auto* key = t->items[2]->get_if<String>();
    const auto* location = t->items[3]->get_if<String>();
    if (type.module != "torch" || !key || !location)
      fail("malformed storage id: expected ('storage', torch.<type>, key: str, location: str, numel: int)");
    const std::int64_t numel = int_of(*t->items[4], "the storage's numel");
    if (numel < 0) fail("storage '" + key->text + "' has a negative size " + std::to_string(numel));
    return Storage{type.name, key->text, location->text, numel};
  }

  ValuePtr stop() {
    if (!marks_.empty() || stack_.size() != 1)
      fail("the stack holds " + std::to_string(stack_.size()) + " values and " + std::to_string(marks_.size()) +
           " marks, expected exactly one value");
    if (pos_ != bytes_.size())
      fail(std::to_string(bytes_.size() - pos_) + " trailing bytes after the end of the pickle");
    return std::move(stack_.back());
  }

  void memo_put(std::uint64_t index) { memo_[index] = top("value"); }
  void memo_get(std::uint64_t index) {
    const auto it = memo_.find(index);
    if (it == memo_.end()) fail("memo entry " + std::to_string(index) + " was never stored");
    stack_.push_back(it->second);
  }

  void step() {
    switch (op_) {
      case 0x80: {
        const auto version = le(1);
        if (version > 5) fail("unsupported pickle protocol " + std::to_string(version));
        break;
      }
      case 0x95: take(le(8)); break;  // FRAME: the framed opcodes follow inline
      case '(': marks_.push_back(stack_.size()); break;
      case '0': pop(); break;
      case '1': pop_mark(); break;
      case 'N': push(std::monostate{}); break;
      case 0x88: push(true); break;
      case 0x89: push(false); break;
      case 'J': push(static_cast<std::int64_t>(static_cast<std::int32_t>(le(4)))); break;
      case 'K': push(static_cast<std::int64_t>(le(1))); break;
      case 'M': push(static_cast<std::int64_t>(le(2))); break;
      case 0x8a: {  // LONG1: little-endian two's complement of n bytes
        const auto n = static_cast<int>(le(1));
        if (n > 8) fail("integer of " + std::to_string(n) + " bytes does not fit in 64 bits");
        std::uint64_t v = n == 0 ? 0 : le(n);
        if (n > 0 && n < 8 && (v >> (8 * n - 1)) & 1u) v |= ~std::uint64_t{0} << (8 * n);
        push(static_cast<std::int64_t>(v));
        break;
      }
      case 'G': {  // BINFLOAT is big-endian
        const auto s = take(8);
        std::uint64_t bits = 0;
        for (const auto b : s) bits = (bits << 8) | b;
        push(std::bit_cast<double>(bits));
        break;
      }
      case 'X': push(String{text(le(4))}); break;
      case 0x8c: push(String{text(le(1))}); break;
      case 'T': {  // torch.load decodes Python 2 strings as UTF-8 text
        const auto n = static_cast<std::int32_t>(le(4));
        if (n < 0) fail("negative string length " + std::to_string(n));
        push(String{text(static_cast<std::uint64_t>(n))});
        break;
      }
      case 'U': push(String{text(le(1))}); break;
      case 'B': push(Bytes{text(le(4))}); break;
      case 'C': push(Bytes{text(le(1))}); break;
      case ')': push(Tuple{}); break;
      case 0x85:
      case 0x86:
      case 0x87: {
        auto items = pop_n(static_cast<std::size_t>(op_ - 0x84));
        push_container(Tuple{items}, items);
        break;
      }
      case 't': {
        auto items = pop_mark();
        push_container(Tuple{items}, items);
        break;
      }
      case ']': push(List{}); break;
      case 'l': {
        auto items = pop_mark();
        push_container(List{items}, items);
        break;
      }
      case 'a': {
        auto item = pop();
        append(target("list"), std::move(item));
        break;
      }
      case 'e': {
        auto items = pop_mark();
        Value& list = target("list");
        for (auto& item : items) append(list, std::move(item));
        break;
      }
      case '}': push(Dict{}); break;
      case 'd': {
        auto items = pop_mark();
        if (items.size() % 2) fail("odd number of keys and values");
        push(Dict{});
        for (std::size_t i = 0; i < items.size(); i += 2) set_item(*stack_.back(), items[i], items[i + 1]);
        break;
      }
      case 's': {
        auto value = pop();
        auto key = pop();
        set_item(target("dict"), std::move(key), std::move(value));
        break;
      }
      case 'u': {
        auto items = pop_mark();
        if (items.size() % 2) fail("odd number of keys and values");
        Value& dict = target("dict");
        for (std::size_t i = 0; i < items.size(); i += 2) set_item(dict, items[i], items[i + 1]);
        break;
      }
      case 'c': {
        auto module = line();
        auto name = line();
        push_global(std::move(module), std::move(name));
        break;
      }
      case 0x93: {
        const auto name = pop();
        const auto module = pop();
        const auto* n = name->get_if<String>();
        const auto* m = module->get_if<String>();
        if (!n || !m) fail("module and name must be str");
        push_global(m->text, n->text);
        break;
      }
      case 'R': {
        auto args = pop();
        const auto callable = pop();
        reduce(global_of(*callable, "the callable"), std::move(args));
        break;
      }
      case 0x81: {
        auto args = pop();
        const auto cls = pop();
        const auto& items = tuple_of(*args, "the argument list");
        push_container(Object{global_of(*cls, "the class"), items, nullptr}, items);
        break;
      }
      case 'b': {
        auto state = pop();
        Value& obj = target("object");
        ValuePtr* slot = nullptr;
        if (auto* o = std::get_if<Object>(&obj.data_)) slot = &o->state;
        if (auto* d = std::get_if<Dict>(&obj.data_)) slot = &d->state;
        if (!slot) fail(std::string("sets the state of ") + obj.describe() + ", expected an object or a dict");
        if (*slot) fail("sets the state of an object twice");
        adopt(obj, *state);
        *slot = std::move(state);
        break;
      }
      case 'Q': {
        const auto pid = pop();
        push(persistent_load(*pid));
        break;
      }
      case 'q': memo_put(le(1)); break;
      case 'r': memo_put(le(4)); break;
      case 0x94: memo_put(memo_.size()); break;
      case 'h': memo_get(le(1)); break;
      case 'j': memo_get(le(4)); break;
      default: {
        char buf[64];
        std::snprintf(buf, sizeof buf, "unsupported pickle opcode 0x%02x", op_);
        std::string what = buf;
        if (op_ >= 0x20 && op_ < 0x7f) what += " ('" + std::string(1, static_cast<char>(op_)) + "')";
        throw Error(label_ + ": " + what + " at offset " + std::to_string(op_at_));
      }
    }
  }

  std::span<const std::uint8_t> bytes_;
  const std::string& label_;
  std::size_t pos_ = 0;
  std::size_t op_at_ = 0;
  std::uint8_t op_ = 0;
  std::vector<ValuePtr> stack_;
  std::vector<std::size_t> marks_;
  std::unordered_map<std::uint64_t, ValuePtr> memo_;
};

ValuePtr load(std::span<const std::uint8_t> bytes, const std::string& label) { return Unpickler(bytes, label).run(); }

}  // namespace odam::io::pickle
