// Writes the seed corpora of the fuzz targets into OUT/<target>/, from the project's own fixtures
// and writers: the sample's poses, intrinsics and ground truth, the bundled associator config,
// the checkpoints of tools/python/make_checkpoint_fixtures.py, and small files written by the
// readers' own writers (detections, map.json, PLY). Seeds are small on purpose: libFuzzer mutates
// short inputs much faster. Each seed is then read by its reader: a seed refused at the first
// check would leave its target little to start from. Usage: odam_fuzz_seeds OUT SOURCE_DIR
// CHECKPOINT_FIXTURES
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/associator/config.h"
#include "host/backend/map_file.h"
#include "host/backend/map_reader.h"
#include "host/backend/observations_file.h"
#include "host/core/error.h"
#include "host/core/superquadric.h"
#include "host/eval/files.h"
#include "host/io/checkpoint.h"
#include "host/io/detections_file.h"
#include "host/io/file.h"
#include "host/io/intrinsics.h"
#include "host/io/matrix_text.h"
#include "host/io/pickle.h"
#include "host/io/ply_file.h"
#include "host/io/scan2cad.h"
#include "host/io/zip_archive.h"

namespace fs = std::filesystem;
using namespace odam;

namespace {

fs::path g_out;

void put(const std::string& target, const std::string& name, const std::string& text) {
  fs::create_directories(g_out / target);
  std::ofstream(g_out / target / name, std::ios::binary) << text;
}
void copy(const std::string& target, const fs::path& from, const std::string& name) {
  fs::create_directories(g_out / target);
  fs::copy_file(from, g_out / target / name, fs::copy_options::overwrite_existing);
}

Detection detection(uint32_t query, uint32_t class_id, double score, std::array<double, 4> box) {
  Detection d;
  d.query = query;
  d.class_id = class_id;
  d.score = score;
  d.box = box;
  return d;
}

void detections() {
  io::DetectionsFile f;
  f.width = 320;
  f.height = 240;
  f.frames = {{0, {detection(0, 5, 0.9, {10, 20, 110, 200}), detection(1, 4, 0.6, {150, 30, 300, 220})}, {}},
              {3, {detection(0, 1, 0.75, {0, 0, 320, 240})}, {}}};
  io::write_detections(g_out / "detections/2d.json", f);
  f.has_3d = f.has_instances = true;
  f.frames[0].detections[0].center = {0.1, -0.2, 2.5};
  f.frames[0].detections[0].size = {0.5, 0.6, 0.9};
  f.frames[0].detections[0].yaw = 0.4;
  f.frames[0].detections[1].center = {-0.5, 0.1, 3};
  f.frames[0].detections[1].size = {1.2, 1.1, 0.8};
  f.frames[1].detections[0].center = {0, 0, 1.5};
  f.frames[1].detections[0].size = {1.5, 0.8, 0.75};
  f.frames[0].instances = {2, 0};
  f.frames[1].instances = {1};
  io::write_detections(g_out / "detections/3d.json", f, {{"made_by", "tests/fuzz/make_seeds.cpp"}});
}

void map() {
  backend::MappedObject chair;
  chair.class_id = 5;
  chair.fit.shape = upright({1, 2, 0.45}, 0.3, {0.3, 0.25, 0.45}, {0.4, 0.6});
  chair.fit.box = {{1, 2, 0.45}, {0.6, 0.5, 0.9}, 0.3};
  chair.fit.usable_views = 3;
  chair.fit.optimised = true;
  chair.frames = {3, 4, 9};
  chair.tracks = {0, 2};
  chair.score = 0.8;
  backend::MappedObject lamp = chair;  // not an evaluation class, no score
  lamp.id = 1;
  lamp.class_id = 12;
  lamp.fit.box.center = {-1, 0, 1};
  lamp.fit.optimised = false;
  lamp.score = -1;
  const std::vector<backend::MappedObject> objects{chair, lamp};
  for (const std::string target : {"map", "predictions"}) {
    fs::create_directories(g_out / target);
    backend::write_map(g_out / target / "map.json", objects, {{"scene", "synth1000_0000"}});
  }
}

// OBS.json from the sample's camera and first two poses, with an object of its ground truth.
void fit_input(const fs::path& sample) {
  const auto matrix = [](const fs::path& path, int rows) {
    std::ifstream in(path);
    nlohmann::json m = nlohmann::json::array();
    for (int r = 0; r < rows; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < 4; ++c) {
        double v = 0;
        in >> v;
        if (c < 3 || rows == 4) row.push_back(v);
      }
      m.push_back(row);
    }
    return m;
  };
  const nlohmann::json k = matrix(sample / "intrinsic/intrinsic_color.txt", 3);
  const nlohmann::json obs = {
      {"K", k},
      {"width", 320},
      {"height", 240},
      {"objects",
       {{{"class", "sofa"},
         {"class_id", 4},
         {"init", {{"center", {3.73, 2.57, 0.40}}, {"yaw", -3.14}, {"size", {1.21, 1.13, 0.81}}}},
         {"observations",
          {{{"T_wc", matrix(sample / "pose/0.txt", 4)}, {"box", {40, 60, 200, 180}}, {"frame", 0}},
           {{"T_wc", matrix(sample / "pose/1.txt", 4)}, {"box", {42, 61, 205, 182}}}}}},
        {{"class_id", 5},
         {"init", {{"center", {1, 1, 0.5}}, {"yaw", 0}, {"size", {0.5, 0.5, 0.9}}}},
         {"observations", nlohmann::json::array()}}}}};
  put("fit_input", "obs.json", obs.dump(1));
}

void ply() {
  io::PlyMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.colours = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.labels = {0, 1, 1, 2};
  m.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{1, 2, 3}}, {{0, 3, 2}}};
  put("ply", "ascii.ply", io::ply_contents(m, io::PlyEncoding::Ascii, "odam fuzz seed", "instance"));
  put("ply", "binary.ply", io::ply_contents(m, io::PlyEncoding::Binary, "", "instance"));
  m.colours.clear();
  m.labels.clear();
  put("ply", "plain.ply", io::ply_contents(m, io::PlyEncoding::Ascii, "", "instance"));
}

// The bundled YAML, and the same settings in JSON under a section (keys are found at any depth).
void associator_config(const fs::path& source) {
  const fs::path yaml = source / "assets/associator.yaml";
  copy("associator_config", yaml, "associator.yaml");
  const associator::AssociatorConfig c = associator::read_config(yaml);
  const nlohmann::json j = {{"model",
                             {{"descriptor_dim", c.descriptor_dim},
                              {"keypoint_encoder", c.keypoint_encoder},
                              {"GNN_layers", c.gnn_layers},
                              {"self_GNN_layers", c.self_gnn_layers}}},
                            {"sinkhorn_iterations", c.sinkhorn_iterations},
                            {"match_threshold", c.match_threshold}};
  put("associator_config", "associator.json", j.dump(1));
  put("associator_config", "sections.yaml",
      "train:\n  lr: 1e-4\nmodel:\n  descriptor_dim: 64\n  keypoint_encoder:\n    - 32\n    - 64\n"
      "  GNN_layers: [self, \"cross\"]  # comment\n  match_threshold: 0.2\n");
}

// Two scans in the layout of full_annotations.json (tests/host/io/scan2cad_test.cpp); the fuzz
// target reads scene0000_00.
void scan2cad() {
  put("scan2cad", "full_annotations.json", R"([
 {"id_scan": "scene0001_00", "trs": {"translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]},
  "aligned_models": []},
 {"id_scan": "scene0000_00",
  "trs": {"translation": [1, 2, 3], "rotation": [0.7071067811865476, -0.7071067811865476, 0, 0], "scale": [1, 1, 1]},
  "aligned_models": [
   {"catid_cad": "03001627", "id_cad": "chair-a", "bbox": [0.25, 0.5, 0.3], "center": [0, 0.1, 0],
    "trs": {"translation": [0.5, 0.4, -2], "rotation": [0.9659258262890683, 0, 0.25881904510252074, 0],
            "scale": [1.2, 0.9, 0.8]}},
   {"catid_cad": "03636649", "bbox": [1, 1, 1], "center": [0, 0, 0],
    "trs": {"translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}},
   {"catid_cad": "04379243", "bbox": [1, 1, 1], "center": [0, 0, 0],
    "trs": {"translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [0.0001, 1, 1]}}]}]
)");
}

// The checkpoint fixtures as they are, their zip archives, and the pickles inside them.
void checkpoints(const fs::path& fixtures) {
  for (const std::string name : {"full.pth", "plain.pth"}) {
    copy("checkpoint_pth", fixtures / name, name);
    copy("zip", fixtures / name, name);
    const io::ZipArchive zip = io::ZipArchive::open(fixtures / name);
    for (const auto& e : zip.entries()) {
      if (!e.name.ends_with("/data.pkl")) continue;
      const auto b = zip.read(e);
      put("pickle", fs::path(name).stem().string() + ".pkl", std::string(b.begin(), b.end()));
    }
  }
  copy("checkpoint_safetensors", fixtures / "tensors.safetensors", "tensors.safetensors");
}

void sample(const fs::path& dir) {
  copy("ground_truth", dir / "gt/objects.json", "objects.json");
  copy("matrix_rows", dir / "pose/0.txt", "0.txt");
  put("matrix_rows", "lost.txt", "-inf -inf -inf -inf\n-inf -inf -inf -inf\n\n-inf -inf -inf -inf\n0 0 0 1\n");
  copy("intrinsics", dir / "intrinsic/intrinsic_color.txt", "intrinsic_color.txt");
  std::string k3;  // the same K as 3x3
  std::ifstream in(dir / "intrinsic/intrinsic_color.txt");
  for (int i = 0; i < 16; ++i) {
    std::string v;
    in >> v;
    if (i < 12 && i % 4 < 3) k3 += v + (i % 4 == 2 ? "\n" : " ");
  }
  put("intrinsics", "k3.txt", k3);
}

// Every seed through the reader its target calls; the first refusal is thrown.
void check_seeds() {
  const auto each = [](const std::string& target, const auto& read) {
    for (const auto& entry : fs::directory_iterator(g_out / target)) read(entry.path());
  };
  each("pickle", [](const fs::path& p) {
    const auto b = io::read_file(p);
    io::pickle::load(b, p.string());
  });
  each("zip", [](const fs::path& p) { io::ZipArchive::open(p); });
  each("checkpoint_pth", [](const fs::path& p) { io::read_checkpoint(p); });
  each("checkpoint_safetensors", [](const fs::path& p) { io::read_checkpoint(p); });
  each("detections", [](const fs::path& p) { io::read_detections(p); });
  each("ground_truth", [](const fs::path& p) { eval::read_ground_truth(p); });
  each("predictions", [](const fs::path& p) { eval::read_predictions(p); });
  each("map", [](const fs::path& p) { backend::read_map(p); });
  each("fit_input", [](const fs::path& p) { backend::read_fit_input(p); });
  each("associator_config", [](const fs::path& p) { associator::read_config(p); });
  each("ply", [](const fs::path& p) { io::read_ply(p); });
  each("matrix_rows", [](const fs::path& p) { io::read_matrix_rows(p); });
  each("intrinsics", [](const fs::path& p) { io::read_intrinsics(p); });
  each("scan2cad", [](const fs::path& p) { io::read_scan2cad(p, "scene0000_00"); });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: odam_fuzz_seeds OUT SOURCE_DIR CHECKPOINT_FIXTURES\n");
    return 2;
  }
  g_out = argv[1];
  const fs::path source = argv[2];
  try {
    fs::create_directories(g_out / "detections");
    detections();
    map();
    fit_input(source / "assets/sample/synth1000_0000");
    ply();
    associator_config(source);
    scan2cad();
    checkpoints(argv[3]);
    sample(source / "assets/sample/synth1000_0000");
    check_seeds();
  } catch (const Error& e) {
    std::fprintf(stderr, "odam_fuzz_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
