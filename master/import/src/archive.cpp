#include <flexflight/master/archive.hpp>
#include <flexflight/master/fmi2_library.hpp>

#include <flexflight/modeldesc/file_limits.hpp>

#include <zip.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace ff::master {

TemporaryDirectory::TemporaryDirectory(const std::string& prefix) {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/" + prefix + "-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (mkdtemp(buf.data()) == nullptr)
    throw ImportError("cannot create a temporary folder from " + pattern);
  path_ = buf.data();
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

namespace {
struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

bool safe_entry(const std::string& name) {
  if (name.empty() || name[0] == '/') return false;
  for (const auto& part : std::filesystem::path(name))
    if (part == "..") return false;
  return true;
}
}  // namespace

namespace {

// The external attributes' Unix file type, when the archive was made on Unix.
bool is_symlink_entry(zip_t* z, zip_uint64_t index) {
  zip_uint8_t opsys = 0;
  zip_uint32_t attributes = 0;
  if (zip_file_get_external_attributes(z, index, 0, &opsys, &attributes) != 0) return false;
  return opsys == ZIP_OPSYS_UNIX && ((attributes >> 16) & 0170000u) == 0120000u;
}

void copy_entry(zip_t* z, zip_uint64_t index, const std::string& where,
                const std::filesystem::path& target, std::uintmax_t cap, std::uintmax_t& total,
                std::uintmax_t total_cap, std::vector<char>& buffer) {
  std::unique_ptr<zip_file_t, ZipFileCloser> f(zip_fopen_index(z, index, 0));
  if (!f) throw ImportError(where + ": cannot read the entry");
  std::ofstream out(target, std::ios::binary);
  if (!out) throw ImportError(where + ": cannot write " + target.string());
  std::uintmax_t written = 0;
  for (;;) {
    const zip_int64_t got = zip_fread(f.get(), buffer.data(), buffer.size());
    if (got < 0) throw ImportError(where + ": the entry is corrupt");
    if (got == 0) break;
    written += static_cast<std::uintmax_t>(got);
    total += static_cast<std::uintmax_t>(got);
    if (written > cap || total > total_cap)  // the sizes in the archive may lie
      throw ImportError(where + ": more than " + std::to_string(written > cap ? cap : total_cap) +
                        " bytes " + (written > cap ? "in one entry" : "in all") +
                        " (raise the limit with the environment variable FF_MAX_FILE_BYTES)");
    out.write(buffer.data(), static_cast<std::streamsize>(got));
  }
  if (!out) throw ImportError(where + ": error writing " + target.string());
}

}  // namespace

void extract_zip(const std::filesystem::path& archive, const std::filesystem::path& destination) {
  int err = 0;
  std::unique_ptr<zip_t, ZipCloser> z(zip_open(archive.c_str(), ZIP_RDONLY, &err));
  if (!z) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    const std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw ImportError("cannot open archive " + archive.string() + ": " + why);
  }
  const std::uintmax_t cap = md::max_file_bytes(), total_cap = 8 * cap;
  std::uintmax_t total = 0;
  const zip_int64_t n = zip_get_num_entries(z.get(), 0);
  std::vector<char> buffer(1 << 16);
  std::set<std::string> seen;
  for (zip_int64_t i = 0; i < n; ++i) {
    const auto index = static_cast<zip_uint64_t>(i);
    const char* raw = zip_get_name(z.get(), index, 0);
    const std::string name = raw ? raw : "";
    const std::string where = archive.string() + ": entry '" + name + "'";
    if (!safe_entry(name)) throw ImportError(where + " would land outside the folder");
    const bool folder = name.back() == '/';
    const std::string key = folder ? name.substr(0, name.size() - 1) : name;
    if (!seen.insert(key).second)
      throw ImportError(where + " appears twice (as a file or a folder)");
    if (is_symlink_entry(z.get(), index))
      throw ImportError(where + " is a symbolic link; FMU and SSP archives hold plain files");
    zip_stat_t st;
    zip_stat_init(&st);
    if (!folder && zip_stat_index(z.get(), index, 0, &st) == 0 && (st.valid & ZIP_STAT_SIZE) &&
        st.size > cap)
      throw ImportError(where + " has " + std::to_string(st.size) +
                        " bytes, more than the limit of " + std::to_string(cap) +
                        " (raise it with the environment variable FF_MAX_FILE_BYTES)");
    const auto target = destination / name;
    try {
      // An entry below a file of the archive, or a file where a folder is.
      for (auto p = target.parent_path(); p != destination && !p.empty(); p = p.parent_path())
        if (std::filesystem::exists(std::filesystem::symlink_status(p)) &&
            !std::filesystem::is_directory(std::filesystem::symlink_status(p)))
          throw ImportError(where + " lies below '" +
                            std::filesystem::relative(p, destination).string() +
                            "', which is a file of the archive");
      if (folder) {
        std::filesystem::create_directories(target);
        continue;
      }
      if (std::filesystem::is_directory(std::filesystem::symlink_status(target)))
        throw ImportError(where + " is a file where the archive has a folder of that name");
      std::filesystem::create_directories(target.parent_path());
    } catch (const std::filesystem::filesystem_error& e) {
      throw ImportError(where + ": " + e.code().message());
    }
    copy_entry(z.get(), index, where, target, cap, total, total_cap, buffer);
  }
}

}  // namespace ff::master
