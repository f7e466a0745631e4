#include "host/io/ply_file.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "host/core/error.h"
#include "host/io/atomic_file.h"
#include "host/io/file.h"
#include "host/io/number_text.h"

namespace odam::io {
namespace {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parse_type(const std::string& s, Type& t) {
  static const std::pair<const char*, Type> names[] = {
      {"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::UInt8},    {"uint8", Type::UInt8},
      {"short", Type::Int16},   {"int16", Type::Int16},     {"ushort", Type::UInt16},  {"uint16", Type::UInt16},
      {"int", Type::Int32},     {"int32", Type::Int32},     {"uint", Type::UInt32},    {"uint32", Type::UInt32},
      {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64}};
  for (const auto& [n, v] : names)
    if (s == n) {
      t = v;
      return true;
    }
  return false;
}

size_t type_size(Type t) {
  switch (t) {
    case Type::Int8:
    case Type::UInt8: return 1;
    case Type::Int16:
    case Type::UInt16: return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32: return 4;
    case Type::Float64: return 8;
  }
  return 0;
}

bool is_integer(Type t) { return t != Type::Float32 && t != Type::Float64; }

static_assert(std::endian::native == std::endian::little, "the binary PLY is written in host byte order");

template <typename T>
void put(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

struct Property {
  std::string name;
  Type type = Type::Float32;
  bool list = false;
  Type count_type = Type::UInt8;
};

struct Element {
  std::string name;
  size_t count = 0;
  std::vector<Property> properties;
};

// A little-endian binary value of type T at p (any alignment), as a double.
template <class T>
double load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return double(v);
}

// Values come from either the ascii words or the binary bytes, one at a time.
class Reader {
 public:
  Reader(const std::filesystem::path& path, const std::vector<uint8_t>& bytes, size_t start, bool binary)
      : path_(path), bytes_(bytes), pos_(start), binary_(binary) {}

  double value(Type t, const std::string& where) {
    if (binary_) {
      const size_t n = type_size(t);
      if (pos_ + n > bytes_.size()) throw Error(path_.string() + ": the file ends inside " + where);
      const uint8_t* p = bytes_.data() + pos_;
      pos_ += n;
      switch (t) {
        case Type::Int8: return double(int8_t(p[0]));
        case Type::UInt8: return double(p[0]);
        case Type::Int16: return load<int16_t>(p);
        case Type::UInt16: return load<uint16_t>(p);
        case Type::Int32: return load<int32_t>(p);
        case Type::UInt32: return load<uint32_t>(p);
        case Type::Float32: return load<float>(p);
        case Type::Float64: return load<double>(p);
      }
      return 0;
    }
    // ascii: the next whitespace-separated word, counting lines for the messages.
    while (pos_ < bytes_.size() && std::isspace(bytes_[pos_])) {
      if (bytes_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(bytes_[pos_])) ++pos_;
    if (start == pos_) throw Error(path_.string() + ": the file ends inside " + where);
    const std::string word(reinterpret_cast<const char*>(bytes_.data()) + start, pos_ - start);
    const std::optional<double> parsed = parse_number(word);
    if (!parsed)
      throw Error(path_.string() + ": line " + std::to_string(line_) + ": '" + word + "' is not a number (" + where +
                  ")");
    const double v = *parsed;
    if (is_integer(t) && v != std::floor(v))
      throw Error(path_.string() + ": line " + std::to_string(line_) + ": '" + word + "' is not an integer (" + where +
                  ")");
    return v;
  }
  void set_line(size_t line) { line_ = line; }

 private:
  const std::filesystem::path& path_;
  const std::vector<uint8_t>& bytes_;
  size_t pos_;
  bool binary_;
  size_t line_ = 1;
};

}  // namespace

PlyMesh read_ply(const std::filesystem::path& path) {
  const std::vector<uint8_t> bytes = read_file(path);
  const std::string bad = path.string() + ": ";
  // The header: lines up to "end_header".
  size_t pos = 0, line_no = 0;
  auto next_line = [&]() -> std::string {
    if (pos >= bytes.size()) throw Error(bad + "no end_header line (not a PLY file?)");
    const size_t end = std::find(bytes.begin() + long(pos), bytes.end(), uint8_t('\n')) - bytes.begin();
    std::string l(reinterpret_cast<const char*>(bytes.data()) + pos, end - pos);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    pos = std::min(end + 1, bytes.size());
    ++line_no;
    return l;
  };
  if (next_line() != "ply") throw Error(bad + "line 1: expected 'ply'");
  bool binary = false, have_format = false;
  std::vector<Element> elements;
  for (std::string l = next_line(); l != "end_header"; l = next_line()) {
    std::istringstream in(l);
    std::string key;
    in >> key;
    const std::string at = bad + "line " + std::to_string(line_no) + ": ";
    if (key == "comment" || key == "obj_info" || key.empty()) continue;
    if (key == "format") {
      std::string f;
      in >> f;
      if (f == "ascii")
        binary = false;
      else if (f == "binary_little_endian")
        binary = true;
      else
        throw Error(at + "format '" + f + "', expected ascii or binary_little_endian");
      have_format = true;
    } else if (key == "element") {
      Element e;
      long long n = -1;
      in >> e.name >> n;
      if (!in || n < 0) throw Error(at + "expected 'element NAME COUNT'");
      e.count = size_t(n);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw Error(at + "a property before any element");
      Property p;
      std::string t;
      in >> t;
      if (t == "list") {
        std::string ct, vt;
        in >> ct >> vt >> p.name;
        if (!parse_type(ct, p.count_type) || !parse_type(vt, p.type) || !is_integer(p.count_type))
          throw Error(at + "expected 'property list COUNT_TYPE VALUE_TYPE NAME'");
        p.list = true;
      } else {
        in >> p.name;
        if (!parse_type(t, p.type)) throw Error(at + "unknown property type '" + t + "'");
      }
      if (p.name.empty()) throw Error(at + "a property without a name");
      elements.back().properties.push_back(p);
    } else {
      throw Error(at + "unexpected header line '" + l + "'");
    }
  }
  if (!have_format) throw Error(bad + "no format line in the header");
  // Every entry takes at least a byte per property, which bounds what a corrupt count may allocate.
  for (const Element& e : elements)
    if (!e.properties.empty() && e.count > (bytes.size() - pos) / e.properties.size())
      throw Error(bad + "element '" + e.name + "' has " + std::to_string(e.count) + " entries of " +
                  std::to_string(e.properties.size()) + " properties, but only " + std::to_string(bytes.size() - pos) +
                  " bytes follow the header (truncated file?)");

  PlyMesh mesh;
  Reader reader(path, bytes, pos, binary);
  reader.set_line(line_no + 1);
  bool have_vertices = false;
  for (const Element& e : elements) {
    if (e.name == "vertex") {
      auto index_of = [&](const char* n) {
        for (size_t i = 0; i < e.properties.size(); ++i)
          if (e.properties[i].name == n && !e.properties[i].list) return int(i);
        return -1;
      };
      const int ix = index_of("x"), iy = index_of("y"), iz = index_of("z");
      if (ix < 0 || iy < 0 || iz < 0) throw Error(bad + "the vertex element needs x, y and z properties");
      const int ir = index_of("red"), ig = index_of("green"), ib = index_of("blue"), ii = index_of("instance");
      const bool colour = ir >= 0 && ig >= 0 && ib >= 0, label = ii >= 0;
      if (label && !is_integer(e.properties[size_t(ii)].type))
        throw Error(bad + "the vertex property 'instance' must be an integer type");
      mesh.positions.resize(e.count);
      if (colour) mesh.colours.resize(e.count);
      if (label) mesh.labels.resize(e.count);
      std::vector<double> v(e.properties.size());
      for (size_t n = 0; n < e.count; ++n) {
        const std::string where = "vertex " + std::to_string(n);
        for (size_t k = 0; k < e.properties.size(); ++k) {
          const Property& p = e.properties[k];
          if (p.list) {
            const double c = reader.value(p.count_type, where);
            for (double j = 0; j < c; ++j) reader.value(p.type, where);
            continue;
          }
          v[k] = reader.value(p.type, where);
        }
        mesh.positions[n] = Eigen::Vector3d(v[size_t(ix)], v[size_t(iy)], v[size_t(iz)]);
        if (!mesh.positions[n].allFinite()) throw Error(bad + where + ": a coordinate is not finite");
        if (colour) {
          const float scale = is_integer(e.properties[size_t(ir)].type) ? 1 / 255.f : 1.f;
          for (int c = 0; c < 3; ++c)
            mesh.colours[n][c] = std::clamp(float(v[size_t(c == 0 ? ir : c == 1 ? ig : ib)]) * scale, 0.f, 1.f);
        }
        if (label) {
          const double id = v[size_t(ii)];
          if (id < INT32_MIN || id > INT32_MAX)
            throw Error(bad + where + ": instance " + std::to_string(id) + " is not an int32");
          mesh.labels[n] = int32_t(id);
        }
      }
      have_vertices = true;
    } else if (e.name == "face") {
      if (!have_vertices) throw Error(bad + "the face element comes before the vertex element");
      int list = -1;
      for (size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].list &&
            (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index"))
          list = int(i);
      if (list < 0) throw Error(bad + "the face element needs a vertex_indices list");
      std::vector<uint32_t> idx;
      for (size_t n = 0; n < e.count; ++n) {
        const std::string where = "face " + std::to_string(n);
        for (size_t k = 0; k < e.properties.size(); ++k) {
          const Property& p = e.properties[k];
          const double c = p.list ? reader.value(p.count_type, where) : 0;
          if (!p.list) {
            reader.value(p.type, where);
            continue;
          }
          idx.clear();
          for (double j = 0; j < c; ++j) {
            const double i = reader.value(p.type, where);
            if (int(k) != list) continue;                          // another list, e.g. texture coordinates
            if (!(i >= 0 && i < double(mesh.positions.size()))) {  // NaN included
              char index[32];
              std::snprintf(index, sizeof index, "%.17g", i);
              throw Error(bad + where + ": vertex index " + index + " out of range (" +
                          std::to_string(mesh.positions.size()) + " vertices)");
            }
            idx.push_back(uint32_t(i));
          }
          if (int(k) != list) continue;
          if (idx.size() < 3) throw Error(bad + where + ": fewer than 3 vertices");
          for (size_t j = 1; j + 1 < idx.size(); ++j) mesh.triangles.push_back({idx[0], idx[j], idx[j + 1]});
        }
      }
    } else {
      // Any other element is skipped value by value; one without properties holds nothing.
      for (size_t n = 0; n < e.count && !e.properties.empty(); ++n)
        for (const Property& p : e.properties) {
          const std::string where = e.name + " " + std::to_string(n);
          const double c = p.list ? reader.value(p.count_type, where) : 1;
          for (double j = 0; j < c; ++j) reader.value(p.type, where);
        }
    }
  }
  if (!have_vertices) throw Error(bad + "no vertex element");
  if (mesh.triangles.empty()) throw Error(bad + "no faces");
  return mesh;
}

std::string ply_contents(const PlyMesh& mesh, PlyEncoding encoding, std::string_view comment, std::string_view label) {
  const bool ascii = encoding == PlyEncoding::Ascii, colour = !mesh.colours.empty(), labelled = !mesh.labels.empty();
  std::string out = std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") + " 1.0\n";
  if (!comment.empty()) out += "comment " + std::string(comment) + "\n";
  out += "element vertex " + std::to_string(mesh.positions.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\n";
  if (colour) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (labelled) out += "property int " + std::string(label) + "\n";
  out += "element face " + std::to_string(mesh.triangles.size()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3d& p = mesh.positions[i];
    std::array<uint8_t, 3> rgb{};
    if (colour)
      for (int c = 0; c < 3; ++c) rgb[size_t(c)] = uint8_t(std::lround(std::clamp(mesh.colours[i][c], 0.f, 1.f) * 255));
    if (ascii) {
      char line[160];
      int n = std::snprintf(line, sizeof line, "%.6g %.6g %.6g", p.x(), p.y(), p.z());
      if (colour) n += std::snprintf(line + n, sizeof line - size_t(n), " %u %u %u", rgb[0], rgb[1], rgb[2]);
      if (labelled) std::snprintf(line + n, sizeof line - size_t(n), " %d", mesh.labels[i]);
      out += line;
      out += "\n";
    } else {
      for (int c = 0; c < 3; ++c) put(out, float(p[c]));
      if (colour)
        for (const uint8_t ch : rgb) put(out, ch);
      if (labelled) put(out, mesh.labels[i]);
    }
  }
  for (const auto& t : mesh.triangles) {
    if (ascii) {
      out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
    } else {
      put(out, uint8_t(3));
      for (const uint32_t k : t) put(out, int32_t(k));
    }
  }
  return out;
}

void write_ply(const std::filesystem::path& path, const PlyMesh& mesh, PlyEncoding encoding, std::string_view comment,
               std::string_view label) {
  write_file_atomically(path, ply_contents(mesh, encoding, comment, label));
}

}  // namespace odam::io
