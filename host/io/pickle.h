#pragma once
// A strict unpickler for the subset of pickle that torch.save writes (protocol 2, plus the
// protocol 3-4 opcodes for bytes, FRAME, MEMOIZE and STACK_GLOBAL). Python values become
// Values; torch's persistent storage ids and tensor rebuild calls become Storage and TensorRef;
// collections.OrderedDict becomes a Dict. A GLOBAL or STACK_GLOBAL may name only an allow-list
// (torch's storage classes, tensor rebuilds, dtypes and device, collections.OrderedDict,
// argparse.Namespace); any other global (os.system, builtins.eval, ...) fails the load where it
// is named, with the dict entry it sits in. Calls of the allowed classes that have no meaning
// here (argparse.Namespace, torch.device) are kept as opaque Objects, never run.
// Recursive structures (a list that contains itself) are rejected.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

namespace odam::io::pickle {

class Value;
using ValuePtr = std::shared_ptr<Value>;

struct String {
  std::string text;
};
struct Bytes {
  std::string data;
};
struct List {
  std::vector<ValuePtr> items;
};
struct Tuple {
  std::vector<ValuePtr> items;
};
// Insertion-ordered, as Python's dict and OrderedDict are.
struct Dict {
  std::vector<std::pair<ValuePtr, ValuePtr>> items;
  ValuePtr state;  // attributes set by BUILD (a state dict's `_metadata`), or null
  std::unordered_map<std::string, std::size_t> by_name;  // positions of the str keys
};
// A module-level class or function named by GLOBAL.
struct Global {
  std::string module, name;
};
// The result of calling a Global (REDUCE or NEWOBJ) that has no meaning here.
struct Object {
  Global type;
  std::vector<ValuePtr> args;
  ValuePtr state;  // from BUILD (e.g. a Namespace's attributes), or null
};
// torch's persistent id ('storage', torch.<type>, key, location, numel).
struct Storage {
  std::string type;  // "FloatStorage", "HalfStorage", "LongStorage", ...
  std::string key;   // the archive entry <archive>/data/<key>
  std::string location;
  std::int64_t numel = 0;
};
// torch._utils._rebuild_tensor_v2: a strided view of a storage, in elements.
struct TensorRef {
  std::shared_ptr<const Storage> storage;
  std::int64_t offset = 0;
  std::vector<std::int64_t> size, stride;
  bool requires_grad = false;
};

class Value {
 public:
  using Data = std::variant<std::monostate, bool, std::int64_t, double, String, Bytes, List, Tuple, Dict, Global,
                            Object, Storage, TensorRef>;
  explicit Value(Data data = {}) : data_(std::move(data)) {}

  const Data& data() const { return data_; }
  template <class T>
  const T* get_if() const {
    return std::get_if<T>(&data_);
  }
  bool is_none() const { return std::holds_alternative<std::monostate>(data_); }
  // For messages: "None", "a bool", "an int", "a float", "a str", "bytes", "a list", "a tuple",
  // "a dict", "a global", "an object", "a storage" or "a tensor".
  const char* describe() const;

  // Typed access; each throws Error naming both kinds when the value is something else.
  bool as_bool() const;
  std::int64_t as_int() const;
  double as_float() const;  // an int is accepted too, as Python would
  const std::string& as_str() const;
  const std::vector<ValuePtr>& items() const;  // of a list or a tuple
  const Dict& as_dict() const;
  const Object& as_object() const;
  const TensorRef& as_tensor() const;
  // The value under a str key of a dict, or nullptr when there is none.
  const Value* find(std::string_view key) const;

 private:
  friend class Unpickler;
  Data data_;
  int depth_ = 0;           // nesting depth of containers below this value
  bool contained_ = false;  // already an element of another value
};

// Unpickles `bytes`; `label` (e.g. "model.pth: archive/data.pkl") starts every error message.
ValuePtr load(std::span<const std::uint8_t> bytes, const std::string& label);

}  // namespace odam::io::pickle
