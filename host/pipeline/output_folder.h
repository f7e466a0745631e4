#pragma once
// odam run's (and odam ablate's) output folder as one consistent set (issues 22 and 26). The run writes everything into
// a staging folder beside DIR (.DIR.odam-run.<pid>), made before the first frame so that an unusable --out fails at
// once; commit() then moves the set into DIR (in one rename when DIR is new) and removes whatever an earlier run left
// there under the names of kRunOutputs (its eval.json, its overlays, ...). A failed run removes its staging folder and
// leaves DIR as it was; so does SIGINT or SIGTERM (io/interrupt_cleanup.h), and neither comes between the renames of a
// commit. Files of other names in DIR are left alone.
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace odam::io {
class RemoveOnInterrupt;
}

namespace odam::pipeline {

// Every name odam run writes into DIR; a new output adds its name here.
inline constexpr std::string_view kRunOutputs[] = {"map.json",        "objects.ply",      "objects.glb", "map.html",
                                                   "detections.json", "assignments.json", "topdown.png", "eval.json",
                                                   "profile.json",    "overlays"};

class OutputFolder {
 public:
  // Makes the staging folder; throws Error naming DIR when it is an empty path, a file,
  // below a file, or cannot be made. `outputs` are the names the verb owns in DIR (odam ablate
  // has its own).
  explicit OutputFolder(std::filesystem::path dir, std::span<const std::string_view> outputs = kRunOutputs);
  // Removes the staging folder unless committed.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  // Where the run writes its files.
  const std::filesystem::path& staging() const { return staging_; }
  // Names this run in map.json's meta: "<start, UTC, ISO 8601> pid <pid>".
  const std::string& run_id() const { return run_id_; }
  // Moves every staged entry into DIR, replacing the earlier one, and removes the names of
  // `outputs` the run did not write. Throws Error naming the entry on failure.
  void commit();

 private:
  std::filesystem::path dir_, staging_;
  std::vector<std::string_view> outputs_;
  std::string run_id_;
  bool committed_ = false;
  std::unique_ptr<io::RemoveOnInterrupt> cleanup_;
};

}  // namespace odam::pipeline
