// Unpacking .fmu/.ssp archives (libzip) into private temporary folders.
#pragma once

#include <filesystem>

namespace ff::master {

// A fresh folder under $TMPDIR (or /tmp), removed with everything in it when
// the object goes.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const std::string& prefix = "flexflight");
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Extracts every entry of a zip archive below `destination`. Refused with
// ImportError naming the archive and entry: an entry that would land outside
// (absolute, or with ".."), a symbolic link, a name given twice, a file and a
// folder of the same name, an entry larger than md::max_file_bytes() or all
// of them together larger than 8 times that (file_limits.hpp).
void extract_zip(const std::filesystem::path& archive, const std::filesystem::path& destination);

}  // namespace ff::master
