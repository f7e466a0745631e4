#pragma once
// Named host tensors read from a PyTorch checkpoint, without Python:
// - .pth as torch.save writes it (>= 1.6): a zip archive holding <archive>/data.pkl and the raw
//   little-endian storages <archive>/data/<key>; the state dict is the top-level "model" entry
//   when there is one, otherwise the top-level dict itself.
// - .safetensors: an 8-byte little-endian header length, a JSON header, then the raw data.
// Tensors are materialised contiguous (row-major) in file order; strided views of a shared
// storage are copied out. Every error is an Error naming the file and the key.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <variant>
#include <vector>

#include "host/io/pickle.h"

namespace odam::io {

enum class DType { float32, float16, int64 };
const char* dtype_name(DType t);

// "[2,3]" (and "[]" for a scalar), as error messages print shapes.
std::string shape_string(std::span<const std::int64_t> shape);

class HostTensor {
 public:
  // float32 values, float16 as IEEE binary16 bits, or int64 values.
  using Data = std::variant<std::vector<float>, std::vector<std::uint16_t>, std::vector<std::int64_t>>;
  // `file` only names the tensor's origin in error messages.
  HostTensor(std::string file, std::string name, std::vector<std::int64_t> shape, Data data);

  const std::string& name() const { return name_; }
  DType dtype() const { return static_cast<DType>(data_.index()); }
  const std::vector<std::int64_t>& shape() const { return shape_; }
  std::int64_t numel() const;

  // The stored values; each throws unless the tensor has that dtype.
  std::span<const float> f32() const;
  std::span<const std::uint16_t> f16() const;
  std::span<const std::int64_t> i64() const;
  // float32 copied, float16 widened exactly; throws for int64.
  std::vector<float> as_float() const;

 private:
  [[noreturn]] void wrong_dtype(const char* want) const;
  std::string file_, name_;
  std::vector<std::int64_t> shape_;
  Data data_;
};

class Checkpoint {
 public:
  const std::filesystem::path& path() const { return path_; }
  std::size_t size() const { return tensors_.size(); }
  bool has(std::string_view name) const;
  // In file order.
  std::vector<std::string> names() const;
  // Throws naming the file and the key, with the nearest existing keys.
  const HostTensor& tensor(std::string_view name) const;
  // tensor(name), after checking that its shape is `shape`.
  const HostTensor& expect(std::string_view name, const std::vector<std::int64_t>& shape) const;
  // The whole pickled object of a .pth (e.g. root().find("epoch")); None for .safetensors.
  const pickle::Value& root() const { return *root_; }

 private:
  friend Checkpoint read_checkpoint(const std::filesystem::path& path);
  void add(HostTensor t);

  std::filesystem::path path_;
  std::vector<HostTensor> tensors_;
  std::unordered_map<std::string, std::size_t> index_;
  pickle::ValuePtr root_;
};

// Reads a .safetensors file by its extension, anything else as a torch.save zip archive.
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace odam::io
