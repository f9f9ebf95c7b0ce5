#include "AtomicOutput.h"

#include <unistd.h>

#include <system_error>

#include "scene/SceneError.h"

namespace fs = std::filesystem;

namespace penumbra::batch {

namespace {

std::string temporaryName(const fs::path& path, const char* kind) {
  return "." + path.filename().string() + "." + kind + "-" + std::to_string(::getpid());
}

fs::path parentOf(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)) {
  std::error_code ec;
  if (path_.filename().empty() || fs::is_directory(path_, ec))
    throw InputError(path_.string() + ": is a folder, expected a file name");
  const fs::path parent = parentOf(path_);
  if (!fs::is_directory(parent, ec))
    throw InputError(path_.string() + ": cannot write: folder '" + parent.string() +
                     "' does not exist");
  temporary_ = parent / temporaryName(path_, "tmp");
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_.string() + ": cannot create the file");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  fs::remove(temporary_, ec);
}

void AtomicFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail()) throw InputError(path_.string() + ": writing the file failed");
  std::error_code ec;
  fs::rename(temporary_, path_, ec);
  if (ec) throw InputError(path_.string() + ": cannot move the file into place: " + ec.message());
  committed_ = true;
}

AtomicDirectory::AtomicDirectory(fs::path path) : path_(std::move(path)) {
  std::error_code ec;
  if (path_.filename().empty()) path_ = path_.parent_path();  // "out/" -> "out"
  if (fs::exists(path_, ec) && !fs::is_directory(path_, ec))
    throw InputError(path_.string() + ": exists and is not a folder");
  intoExisting_ = fs::is_directory(path_, ec);
  if (intoExisting_) {
    staging_ = path_ / temporaryName(path_, "staging");
  } else {
    const fs::path parent = parentOf(path_);
    if (!fs::is_directory(parent, ec))
      throw InputError(path_.string() + ": cannot write: folder '" + parent.string() +
                       "' does not exist");
    staging_ = parent / temporaryName(path_, "staging");
  }
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec)
    throw InputError(path_.string() + ": cannot create a staging folder: " + ec.message());
}

AtomicDirectory::~AtomicDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void AtomicDirectory::commit() {
  std::error_code ec;
  if (!intoExisting_) {
    fs::rename(staging_, path_, ec);
    if (ec)
      throw InputError(path_.string() + ": cannot move the output folder into place: " +
                       ec.message());
  } else {
    for (const auto& entry : fs::directory_iterator(staging_)) {
      fs::rename(entry.path(), path_ / entry.path().filename(), ec);
      if (ec)
        throw InputError((path_ / entry.path().filename()).string() +
                         ": cannot move the file into place: " + ec.message());
    }
    fs::remove(staging_, ec);
  }
  committed_ = true;
}

}  // namespace penumbra::batch
