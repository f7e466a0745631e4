#include "host/io/checkpoint.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "host/core/error.h"
#include "host/io/file.h"
#include "host/io/json_fields.h"
#include "host/io/zip_archive.h"
#include "runtime/half.h"

namespace odam::io {

// Storages and safetensors data are little-endian and copied as they are.
static_assert(std::endian::native == std::endian::little);
// HostTensor::dtype() is the index of the data's alternative.
template <DType t, class T>
constexpr bool holds_at = std::is_same_v<std::variant_alternative_t<static_cast<std::size_t>(t), HostTensor::Data>, T>;
static_assert(holds_at<DType::float32, std::vector<float>> && holds_at<DType::float16, std::vector<std::uint16_t>> &&
              holds_at<DType::int64, std::vector<std::int64_t>>);

const char* dtype_name(DType t) {
  switch (t) {
    case DType::float32: return "float32";
    case DType::float16: return "float16";
    case DType::int64: return "int64";
  }
  return "?";
}

std::string shape_string(std::span<const std::int64_t> shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? "," : "") + std::to_string(shape[i]);
  return s + "]";
}

namespace {

std::size_t dtype_size(DType t) { return t == DType::float32 ? 4 : t == DType::float16 ? 2 : 8; }

std::string in_quotes(std::string_view s) { return "'" + std::string(s) + "'"; }

// Product of the sizes, or -1 when a size is negative or the product overflows int64.
std::int64_t checked_numel(std::span<const std::int64_t> shape) {
  std::int64_t n = 1;
  for (const auto d : shape)
    if (d < 0 || __builtin_mul_overflow(n, d, &n)) return -1;
  return n;
}

template <class T>
std::vector<T> copy_contiguous(std::span<const std::uint8_t> bytes) {
  std::vector<T> out(bytes.size() / sizeof(T));
  // An empty tensor's data may be null, which memcpy must not be given even for 0 bytes.
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

HostTensor::Data contiguous_data(DType t, std::span<const std::uint8_t> bytes) {
  switch (t) {
    case DType::float32: return copy_contiguous<float>(bytes);
    case DType::float16: return copy_contiguous<std::uint16_t>(bytes);
    case DType::int64: return copy_contiguous<std::int64_t>(bytes);
  }
  return {};
}

// Copies the elements a view addresses, in row-major order. The caller has checked that every
// addressed element lies inside `storage`.
template <class T>
std::vector<T> gather(std::span<const std::uint8_t> storage, std::int64_t offset, const std::vector<std::int64_t>& size,
                      const std::vector<std::int64_t>& stride, std::int64_t numel) {
  std::vector<T> out(static_cast<std::size_t>(numel));
  if (numel == 0) return out;
  // Row-major strides (size-1 dimensions aside) are one block copy: the usual case.
  bool contiguous = true;
  std::int64_t expected = 1;
  for (std::size_t d = size.size(); d-- > 0;) {
    if (size[d] == 1) continue;
    contiguous = contiguous && stride[d] == expected;
    expected *= size[d];
  }
  if (contiguous) {
    std::memcpy(out.data(), storage.data() + static_cast<std::size_t>(offset) * sizeof(T), out.size() * sizeof(T));
    return out;
  }
  std::vector<std::int64_t> index(size.size(), 0);
  std::int64_t at = offset;
  for (std::size_t n = 0; n < out.size(); ++n) {
    std::memcpy(&out[n], storage.data() + static_cast<std::size_t>(at) * sizeof(T), sizeof(T));
    for (std::size_t d = size.size(); d-- > 0;) {
      at += stride[d];
      if (++index[d] < size[d]) break;
      at -= stride[d] * size[d];
      index[d] = 0;
    }
  }
  return out;
}

HostTensor::Data gather_data(DType t, std::span<const std::uint8_t> storage, const pickle::TensorRef& v,
                             std::int64_t numel) {
  switch (t) {
    case DType::float32: return gather<float>(storage, v.offset, v.size, v.stride, numel);
    case DType::float16: return gather<std::uint16_t>(storage, v.offset, v.size, v.stride, numel);
    case DType::int64: return gather<std::int64_t>(storage, v.offset, v.size, v.stride, numel);
  }
  return {};
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// ---- .pth -----------------------------------------------------------------------------------

struct StorageData {
  DType dtype;
  std::int64_t numel;
  std::span<const std::uint8_t> bytes;
};

class PthReader {
 public:
  PthReader(const std::filesystem::path& path, std::vector<std::uint8_t> bytes)
      : file_(path.string()), zip_(check_not_legacy(std::move(bytes)), file_) {}

  pickle::ValuePtr root() {
    std::string pkl;
    for (const auto& e : zip_.entries()) {
      const auto slash = e.name.find('/');
      if (slash != std::string::npos && slash > 0 && e.name.substr(slash) == "/data.pkl") {
        if (!pkl.empty())
          throw Error(file_ + ": the zip archive holds both " + in_quotes(pkl) + " and " + in_quotes(e.name) +
                      "; expected one <archive>/data.pkl");
        pkl = e.name;
      }
    }
    if (pkl.empty()) throw Error(file_ + ": no <archive>/data.pkl in the zip archive; not a torch.save checkpoint");
    prefix_ = pkl.substr(0, pkl.find('/') + 1);
    if (const ZipEntry* order = zip_.find(prefix_ + "byteorder")) {
      const auto b = zip_.read(*order);
      if (std::string_view(reinterpret_cast<const char*>(b.data()), b.size()) != "little")
        throw Error(file_ + ": " + order->name + " says the storages are not little-endian");
    }
    return pickle::load(zip_.read(pkl), file_ + ": " + pkl);
  }

  HostTensor tensor(const std::string& key, const pickle::TensorRef& v) {
    const StorageData& s = storage(key, *v.storage);
    const std::string what = file_ + ": key " + in_quotes(key);
    const std::int64_t numel = checked_numel(v.size);
    if (numel < 0) throw Error(what + ": invalid size " + shape_string(v.size));
    if (numel > s.numel)
      throw Error(what + " has " + std::to_string(numel) + " elements but its storage " +
                  in_quotes(prefix_ + "data/" + v.storage->key) + " holds " + std::to_string(s.numel) +
                  " (overlapping or expanded views are not supported)");
    if (numel > 0) {
      // The last element the view addresses must lie inside the storage.
      std::int64_t last = v.offset;
      bool ok = v.offset >= 0;
      for (std::size_t d = 0; d < v.size.size() && ok; ++d) {
        std::int64_t step = 0;
        ok = v.stride[d] >= 0 && !__builtin_mul_overflow(v.size[d] - 1, v.stride[d], &step) &&
             !__builtin_add_overflow(last, step, &last);
      }
      if (!ok || last >= s.numel)
        throw Error(what + ": view (offset " + std::to_string(v.offset) + ", size " + shape_string(v.size) +
                    ", stride " + shape_string(v.stride) + ") reaches past its storage " +
                    in_quotes(prefix_ + "data/" + v.storage->key) + " of " + std::to_string(s.numel) +
                    " elements (truncated storage?)");
    }
    return HostTensor(file_, key, v.size, gather_data(s.dtype, s.bytes, v, numel));
  }

 private:
  std::vector<std::uint8_t> check_not_legacy(std::vector<std::uint8_t> bytes) const {
    // Before 1.6, torch.save wrote a bare pickle that starts with PROTO 2 and a LONG1 magic number.
    if (bytes.size() >= 4 && bytes[0] == 0x80 && bytes[1] == 0x02 && bytes[2] == 0x8a)
      throw Error(file_ +
                  ": legacy (PyTorch < 1.6) torch.save format is not supported; re-save it with a newer PyTorch");
    return bytes;
  }

  const StorageData& storage(const std::string& key, const pickle::Storage& s) {
    const std::string entry = prefix_ + "data/" + s.key;
    DType dtype;
    if (s.type == "FloatStorage")
      dtype = DType::float32;
    else if (s.type == "HalfStorage")
      dtype = DType::float16;
    else if (s.type == "LongStorage")
      dtype = DType::int64;
    else
      throw Error(file_ + ": key " + in_quotes(key) + " has unsupported storage type torch." + s.type +
                  "; expected FloatStorage, HalfStorage or LongStorage");
    if (const auto it = storages_.find(s.key); it != storages_.end()) {
      if (it->second.dtype != dtype || it->second.numel != s.numel)
        throw Error(file_ + ": key " + in_quotes(key) + " reads storage " + in_quotes(entry) + " as " +
                    std::to_string(s.numel) + " " + dtype_name(dtype) + " elements, another key as " +
                    std::to_string(it->second.numel) + " " + dtype_name(it->second.dtype));
      return it->second;
    }
    const ZipEntry* e = zip_.find(entry);
    if (!e) throw Error(file_ + ": key " + in_quotes(key) + ": storage " + in_quotes(entry) + " is missing");
    const std::size_t item = dtype_size(dtype);
    if (static_cast<std::uint64_t>(s.numel) > std::numeric_limits<std::uint64_t>::max() / item ||
        e->size != static_cast<std::uint64_t>(s.numel) * item)
      throw Error(file_ + ": key " + in_quotes(key) + ": storage " + in_quotes(entry) + " holds " +
                  std::to_string(e->size) + " bytes, expected " + std::to_string(s.numel) + " " + dtype_name(dtype) +
                  " elements (" + std::to_string(static_cast<std::uint64_t>(s.numel) * item) + " bytes)");
    return storages_.emplace(s.key, StorageData{dtype, s.numel, zip_.read(*e)}).first->second;
  }

  std::string file_;
  ZipArchive zip_;
  std::string prefix_;  // "<archive>/"
  std::unordered_map<std::string, StorageData> storages_;
};

// ---- .safetensors ---------------------------------------------------------------------------

DType safetensors_dtype(const std::string& file, const std::string& key, const std::string& dtype) {
  if (dtype == "F32") return DType::float32;
  if (dtype == "F16") return DType::float16;
  if (dtype == "I64") return DType::int64;
  throw Error(file + ": key " + in_quotes(key) + " has unsupported dtype " + dtype + "; expected F32, F16 or I64");
}

std::vector<HostTensor> read_safetensors(const std::string& file, std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 8) throw Error(file + ": not a safetensors file (shorter than its 8-byte header length)");
  std::uint64_t header_len = 0;
  for (int i = 7; i >= 0; --i) header_len = (header_len << 8) | bytes[static_cast<std::size_t>(i)];
  if (header_len > bytes.size() - 8)
    throw Error(file + ": safetensors header of " + std::to_string(header_len) +
                " bytes runs past the end of the file (" + std::to_string(bytes.size()) + " bytes)");
  const auto header = bytes.subspan(8, static_cast<std::size_t>(header_len));
  const auto data = bytes.subspan(8 + static_cast<std::size_t>(header_len));
  const nlohmann::ordered_json json =
      parse_ordered_json({reinterpret_cast<const char*>(header.data()), header.size()}, file + ": safetensors header");
  if (!json.is_object()) throw Error(file + ": safetensors header is not a JSON object");
  std::vector<HostTensor> out;
  for (const auto& [key, entry] : json.items()) {
    if (key == "__metadata__") continue;
    const std::string what = file + ": key " + in_quotes(key);
    const auto bad = [&](const std::string& why) { return Error(what + ": " + why); };
    if (!entry.is_object() || !entry.contains("dtype") || !entry["dtype"].is_string() || !entry.contains("shape") ||
        !entry["shape"].is_array() || !entry.contains("data_offsets") || !entry["data_offsets"].is_array() ||
        entry["data_offsets"].size() != 2)
      throw bad("expected {\"dtype\": str, \"shape\": [int], \"data_offsets\": [begin, end]}");
    const DType dtype = safetensors_dtype(file, key, entry["dtype"].get<std::string>());
    std::vector<std::int64_t> shape;
    for (const auto& d : entry["shape"]) {
      if (!d.is_number_unsigned() || d.get<std::uint64_t>() > std::uint64_t{std::numeric_limits<std::int64_t>::max()})
        throw bad("shape " + entry["shape"].dump() + " is not a list of non-negative integers");
      shape.push_back(d.get<std::int64_t>());
    }
    const auto& offsets = entry["data_offsets"];
    if (!offsets[0].is_number_unsigned() || !offsets[1].is_number_unsigned())
      throw bad("data_offsets " + offsets.dump() + " are not non-negative integers");
    const auto begin = offsets[0].get<std::uint64_t>();
    const auto end = offsets[1].get<std::uint64_t>();
    if (begin > end || end > data.size())
      throw bad("data_offsets " + offsets.dump() + " lie outside the " + std::to_string(data.size()) +
                " data bytes (truncated file?)");
    const std::int64_t numel = checked_numel(shape);
    const std::size_t item = dtype_size(dtype);
    if (numel < 0 || static_cast<std::uint64_t>(numel) > (end - begin) / item ||
        static_cast<std::uint64_t>(numel) * item != end - begin)
      throw bad("data_offsets " + offsets.dump() + " hold " + std::to_string(end - begin) + " bytes, but shape " +
                shape_string(shape) + " of " + dtype_name(dtype) + " needs " +
                (numel < 0 ? std::string("more") : std::to_string(static_cast<std::uint64_t>(numel) * item)));
    out.emplace_back(
        file, key, std::move(shape),
        contiguous_data(dtype, data.subspan(static_cast<std::size_t>(begin), static_cast<std::size_t>(end - begin))));
  }
  return out;
}

}  // namespace

// ---- HostTensor -----------------------------------------------------------------------------

HostTensor::HostTensor(std::string file, std::string name, std::vector<std::int64_t> shape, Data data)
    : file_(std::move(file)), name_(std::move(name)), shape_(std::move(shape)), data_(std::move(data)) {
  const std::size_t stored = std::visit([](const auto& v) { return v.size(); }, data_);
  const std::int64_t numel = checked_numel(shape_);
  if (numel < 0 || static_cast<std::uint64_t>(numel) != stored)
    throw Error(file_ + ": key " + in_quotes(name_) + ": shape " + shape_string(shape_) + " does not match its " +
                std::to_string(stored) + " values");
}

std::int64_t HostTensor::numel() const { return checked_numel(shape_); }

void HostTensor::wrong_dtype(const char* want) const {
  throw Error(file_ + ": key " + in_quotes(name_) + " is " + dtype_name(dtype()) + ", expected " + want);
}

std::span<const float> HostTensor::f32() const {
  if (const auto* v = std::get_if<std::vector<float>>(&data_)) return *v;
  wrong_dtype("float32");
}
std::span<const std::uint16_t> HostTensor::f16() const {
  if (const auto* v = std::get_if<std::vector<std::uint16_t>>(&data_)) return *v;
  wrong_dtype("float16");
}
std::span<const std::int64_t> HostTensor::i64() const {
  if (const auto* v = std::get_if<std::vector<std::int64_t>>(&data_)) return *v;
  wrong_dtype("int64");
}

std::vector<float> HostTensor::as_float() const {
  if (const auto* v = std::get_if<std::vector<float>>(&data_)) return *v;
  if (const auto* h = std::get_if<std::vector<std::uint16_t>>(&data_)) {
    std::vector<float> out(h->size());
    std::transform(h->begin(), h->end(), out.begin(), rt::half_to_float);
    return out;
  }
  wrong_dtype("float32 or float16");
}

// ---- Checkpoint -----------------------------------------------------------------------------

void Checkpoint::add(HostTensor t) {
  if (!index_.emplace(t.name(), tensors_.size()).second)
    throw Error(path_.string() + ": key " + in_quotes(t.name()) + " appears twice");
  tensors_.push_back(std::move(t));
}

bool Checkpoint::has(std::string_view name) const { return index_.count(std::string(name)) != 0; }

std::vector<std::string> Checkpoint::names() const {
  std::vector<std::string> out;
  out.reserve(tensors_.size());
  for (const auto& t : tensors_) out.push_back(t.name());
  return out;
}

const HostTensor& Checkpoint::tensor(std::string_view name) const {
  if (const auto it = index_.find(std::string(name)); it != index_.end()) return tensors_[it->second];
  std::string msg = path_.string() + ": no tensor " + in_quotes(name);
  if (tensors_.empty()) throw Error(msg + ": the checkpoint holds no tensors");
  std::vector<std::pair<std::size_t, std::size_t>> nearest;  // (distance, index)
  for (std::size_t i = 0; i < tensors_.size(); ++i) nearest.emplace_back(edit_distance(name, tensors_[i].name()), i);
  const std::size_t shown = std::min<std::size_t>(3, nearest.size());
  std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(shown), nearest.end());
  msg += " among its " + std::to_string(tensors_.size()) + " tensors; nearest:";
  for (std::size_t i = 0; i < shown; ++i) msg += (i ? ", " : " ") + in_quotes(tensors_[nearest[i].second].name());
  throw Error(msg);
}

const HostTensor& Checkpoint::expect(std::string_view name, const std::vector<std::int64_t>& shape) const {
  const HostTensor& t = tensor(name);
  if (t.shape() != shape)
    throw Error(path_.string() + ": key " + in_quotes(name) + " has shape " + shape_string(t.shape()) + ", expected " +
                shape_string(shape));
  return t;
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  Checkpoint ck;
  ck.path_ = path;
  const std::string file = path.string();
  std::vector<std::uint8_t> bytes = read_file(path);
  if (path.extension() == ".safetensors") {
    ck.root_ = std::make_shared<pickle::Value>();
    for (auto& t : read_safetensors(file, bytes)) ck.add(std::move(t));
    return ck;
  }
  PthReader pth(path, std::move(bytes));
  ck.root_ = pth.root();
  const pickle::Value* state = ck.root_.get();
  if (!state->get_if<pickle::Dict>())
    throw Error(file + ": the pickled object is " + std::string(state->describe()) + ", expected a dict");
  if (const pickle::Value* model = state->find("model")) {
    if (!model->get_if<pickle::Dict>())
      throw Error(file + ": 'model' is " + std::string(model->describe()) + ", expected a dict of tensors");
    state = model;
  }
  // Entries that are not tensors (a nested optimizer state, say) stay reachable through root().
  for (const auto& [key, value] : state->as_dict().items) {
    const auto* tensor = value->get_if<pickle::TensorRef>();
    if (!tensor) continue;
    const auto* name = key->get_if<pickle::String>();
    if (!name)
      throw Error(file + ": the state dict has a tensor under a key that is " + std::string(key->describe()) +
                  ", expected a str");
    ck.add(pth.tensor(name->text, *tensor));
  }
  return ck;
}

}  // namespace odam::io
