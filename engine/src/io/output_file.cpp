#include "fuzzy/engine/output_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace fuzzy {
namespace {

namespace fs = std::filesystem;

/// The temporary file, removed when it goes out of scope unless it was put in place.
class Temporary {
 public:
  explicit Temporary(std::string path) : path_(std::move(path)) {}
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  ~Temporary() {
    std::error_code ec;
    if (!placed_) fs::remove(path_, ec);
  }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  void placed() noexcept { placed_ = true; }

 private:
  std::string path_;
  bool placed_ = false;
};

bool fault_injected(std::string_view point) {
  const char* fault = std::getenv("FUZZC_INJECT_FAULT");
  return fault != nullptr && point == fault;
}

}  // namespace

void write_atomically(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return;
  }
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string name = (folder / fmt::format(".{}.XXXXXX", target.filename().string())).string();
  const int fd = mkstemp(name.data());
  if (fd < 0) throw std::runtime_error(fmt::format("{}: error: cannot write: {}", path, std::strerror(errno)));
  Temporary temporary(name);
  FILE* f = fdopen(fd, "wb");
  const bool written = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 &&
                       fsync(fd) == 0;
  const bool closed = f != nullptr ? std::fclose(f) == 0 : ::close(fd) == 0;
  if (!written || !closed) throw std::runtime_error(fmt::format("{}: error: cannot write", path));
  if (fault_injected("write")) throw std::logic_error(fmt::format("fault injected before {} was put in place (FUZZC_INJECT_FAULT=write)", path));
  // mkstemp makes the file 0600; a header should be readable like any other.
  std::error_code ec;
  const auto existing = fs::status(target, ec);
  fs::permissions(temporary.path(),
                  fs::exists(existing) ? existing.permissions()
                                       : fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read,
                  ec);
  fs::rename(temporary.path(), target, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: error: cannot replace: {}", path, ec.message()));
  temporary.placed();
}

}  // namespace fuzzy
