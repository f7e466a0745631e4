#pragma once
// A list of scenes to run, in the layout of ScanNet's scannetv2_val.txt: one scene id per line
// (odam batch, odam gt-from-scan2cad --list). Blank lines and lines starting with '#' are
// skipped; surrounding spaces and a Windows line end are trimmed.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace odam::io {

// The most scenes a list may hold (ScanNet has 1,513 scans, ARKitScenes about 5,000).
constexpr size_t kMaxScenes = 100000;

// The ids in file order. Throws Error naming the file and line when an id holds anything but
// letters, digits, '_' and '-' (an id names a folder under --root and one under --out, so a '/'
// or '..' could reach outside them), is longer than 200 characters, or comes twice; and when
// the list is empty, too long, or not readable.
std::vector<std::string> read_scene_list(const std::filesystem::path& path);

// One part of a list split over machines: "K/N" takes the scenes at positions K-1, K-1+N,
// K-1+2N, ... (so N shards, K = 1..N, cover the list once). Throws std::invalid_argument unless
// `spec` is two integers with 1 <= K <= N <= kMaxScenes.
struct Shard {
  size_t k = 1, n = 1;
};
Shard parse_shard(const std::string& spec);
std::vector<std::string> shard_of(const std::vector<std::string>& scenes, const Shard& shard);

}  // namespace odam::io
