#include "montecarlo/spill.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "src/core/error.hpp"

namespace ftaudit::montecarlo::detail {

namespace {
[[noreturn]] void fail(const std::string& what) {
  throw CommandFailed("spill file: " + what + ": " + std::strerror(errno));
}

/// An unnamed file in dir: O_TMPFILE where the file system has it, else a unique name that is
/// unlinked at once (either way the space is freed when the descriptor is closed).
int open_anonymous(const std::string& dir_in) {
  std::string dir = dir_in;
  if (dir.empty()) {
    std::error_code ec;
    dir = std::filesystem::temp_directory_path(ec).string();
    if (ec || dir.empty()) dir = "/tmp";
  }
#ifdef O_TMPFILE
  const int fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0) return fd;
#endif
  std::string name = dir + "/.ftaudit-spill-XXXXXX";
  const int fd2 = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd2 < 0) fail("cannot create a temporary file in " + dir);
  ::unlink(name.c_str());
  return fd2;
}
}  // namespace

SpillFile::SpillFile(const std::string& dir) : fd_(open_anonymous(dir)) {}

SpillFile::SpillFile(SpillFile&& o) noexcept : fd_(o.fd_), end_(o.end_) {
  o.fd_ = -1;
  o.end_ = 0;
}

SpillFile& SpillFile::operator=(SpillFile&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    end_ = o.end_;
    o.fd_ = -1;
    o.end_ = 0;
  }
  return *this;
}

SpillFile::~SpillFile() {
  if (fd_ >= 0) ::close(fd_);
}

void SpillFile::append(const double* v, std::size_t count) {
  const char* p = reinterpret_cast<const char*>(v);
  std::size_t left = count * sizeof(double);
  while (left > 0) {
    const ssize_t w = ::pwrite(fd_, p, left, static_cast<off_t>(end_));
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("write");
    }
    p += w, left -= static_cast<std::size_t>(w), end_ += static_cast<std::uint64_t>(w);
  }
}

void SpillFile::read(std::uint64_t offset, double* v, std::size_t count) const {
  char* p = reinterpret_cast<char*>(v);
  std::size_t left = count * sizeof(double);
  while (left > 0) {
    const ssize_t r = ::pread(fd_, p, left, static_cast<off_t>(offset));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) fail("short read");
    p += r, left -= static_cast<std::size_t>(r), offset += static_cast<std::uint64_t>(r);
  }
}

std::uint64_t order_key(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return (b >> 63) ? ~b : b | (std::uint64_t{1} << 63);
}

double from_order_key(std::uint64_t k) {
  const std::uint64_t b = (k >> 63) ? k & ~(std::uint64_t{1} << 63) : ~k;
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

}  // namespace ftaudit::montecarlo::detail
