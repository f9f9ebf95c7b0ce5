#pragma once
// Outputs that appear whole or not at all: a file written under a temporary
// name beside its destination and renamed at the end; a folder of files
// staged in a temporary folder and moved into place at the end. Dropped
// without commit() (an error was thrown), they leave nothing behind.

#include <filesystem>
#include <fstream>
#include <string>

namespace penumbra::batch {

class AtomicFile {
 public:
  /// Opens `<dir>/.<name>.tmp-<pid>` beside `path`. Throws InputError when it
  /// cannot (missing folder, `path` is a folder, no permission).
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames onto the destination (replacing it).
  void commit();

 private:
  std::filesystem::path path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

class AtomicDirectory {
 public:
  /// Stages into a fresh temporary folder: beside `path` when `path` does not
  /// exist yet (commit renames the folder), inside it when it is an existing
  /// folder (commit moves each file in, replacing same-named files and
  /// leaving other files alone). Throws InputError when `path` is a file or
  /// its parent folder does not exist.
  explicit AtomicDirectory(std::filesystem::path path);
  ~AtomicDirectory();
  AtomicDirectory(const AtomicDirectory&) = delete;
  AtomicDirectory& operator=(const AtomicDirectory&) = delete;

  /// Where to write `name` before commit().
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  void commit();

 private:
  std::filesystem::path path_, staging_;
  bool intoExisting_ = false;
  bool committed_ = false;
};

}  // namespace penumbra::batch
