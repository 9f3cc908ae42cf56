#include "src/core/out_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/core/error.hpp"
#include "src/core/provenance.hpp"
#include "src/core/sha256.hpp"

namespace ftaudit {
namespace fs = std::filesystem;

namespace {

constexpr const char* kLock = ".ftaudit.lock";
constexpr const char* kManifest = "manifest.json";

std::string slurp(const fs::path& p, bool& ok) {
  std::ifstream in(p, std::ios::binary);
  ok = static_cast<bool>(in);
  std::ostringstream ss;
  if (ok) ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> command_line() {
  bool ok = false;
  const std::string raw = slurp("/proc/self/cmdline", ok);
  std::vector<std::string> args;
  std::string cur;
  for (char c : raw) {
    if (c == '\0') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) args.push_back(cur);
  return args;
}

void write_all(int fd, const std::string& text, const std::string& what) {
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t w = ::write(fd, text.data() + off, text.size() - off);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw CommandFailed("cannot write " + what + ": " + std::strerror(errno));
    }
    off += static_cast<std::size_t>(w);
  }
}

/// A fresh, unique file next to target (mkstemp); returns its name.
std::string make_temp(const fs::path& target) {
  std::string name(".");
  name.append(target.filename().string());
  name.append(".tmp.XXXXXX");
  const std::string tmpl = (target.parent_path() / name).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) throw CommandFailed("cannot create a temporary for " + target.string() + ": " + std::strerror(errno));
  // mkstemp creates 0600; give the file the mode a plain open() would (0666 & ~umask).
  static const mode_t mask = [] {
    const mode_t m = ::umask(0);
    ::umask(m);
    return m;
  }();
  ::fchmod(fd, static_cast<mode_t>(0666U & ~static_cast<unsigned>(mask)));
  ::close(fd);
  return std::string(buf.data());
}

void atomic_write(const fs::path& target, const std::string& text) {
  const std::string tmp = make_temp(target);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw CommandFailed("cannot write " + tmp + ": " + std::strerror(errno));
  try {
    write_all(fd, text, tmp);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    ::unlink(tmp.c_str());
    throw CommandFailed("cannot rename " + tmp + " to " + target.string() + ": " + ec.message());
  }
}

void clear_dir(const fs::path& dir) {
  // --force never clears the root, the home directory or the working directory.
  std::error_code guard;
  const fs::path abs = fs::weakly_canonical(fs::absolute(dir), guard);
  const char* home = std::getenv("HOME");
  if (abs == abs.root_path() || (home && fs::equivalent(abs, home, guard)) ||
      fs::equivalent(abs, fs::current_path(), guard))
    throw InvalidParameter("out", dir.string(),
                           "with --force, a directory other than /, $HOME and the working directory");
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename() == kLock) continue;
    std::error_code ec;
    fs::remove_all(e.path(), ec);
    if (ec) throw CommandFailed("cannot clear " + e.path().string() + ": " + ec.message());
  }
}

/// sha256 of a file, read in blocks (constant memory); false when it cannot be read.
bool file_digest(const fs::path& p, std::string& hex) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  Sha256 h;
  std::string buf(1 << 16, '\0');
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h.update(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())));
  }
  hex = h.hex();
  return true;
}

std::string describe_manifest(const nlohmann::json& m) {
  std::string d = manifest_text(m, "describe");
  if (d.empty()) d = "a " + manifest_text(m, "kind", "?") + " run";
  return d;
}

/// The files an old manifest lists (rel -> digest), each a relative path inside the directory
/// without "..": a rerun removes them, so a name outside it is refused before anything is removed.
std::map<std::string, std::string> listed_files(const nlohmann::json& old, const std::string& dir) {
  std::map<std::string, std::string> out;
  if (!old.is_object() || !old.contains("files") || !old["files"].is_object()) return out;
  for (const auto& [rel, sha] : old["files"].items()) {
    const fs::path p(rel);
    bool inside = !rel.empty() && p.is_relative();
    for (const auto& part : p) inside = inside && part != "..";
    if (!inside)
      throw InvalidParameter("out", dir,
                             "a directory whose manifest.json lists its own files; it lists " + rel +
                                 ", outside it (another --out, or --force to clear the directory)");
    out[rel] = sha.is_string() ? sha.get<std::string>() : std::string();
  }
  return out;
}

}  // namespace

std::string manifest_text(const nlohmann::json& m, const char* key, const std::string& fallback) {
  if (!m.is_object() || !m.contains(key) || !m[key].is_string()) return fallback;
  return m[key].get<std::string>();
}

std::string digest_of(const std::string& text) {
  return sha256_hex(text);
}

void write_file_atomically(const std::string& path, const std::string& text) {
  atomic_write(path, text);
}

void check_output_file(const char* option, const std::string& file) {
  const fs::path path = fs::absolute(file), parent = path.parent_path();
  if (!fs::is_directory(parent) || fs::is_directory(path))
    throw InvalidParameter(option, file, "a file in an existing directory");
  std::string probe = (parent / ".ftaudit-probe-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd >= 0) {
    ::close(fd);
    ::unlink(probe.c_str());
  }
  const bool file_ok = !fs::exists(path) || ::access(path.c_str(), W_OK) == 0;
  if (fd < 0 || !file_ok)
    throw InvalidParameter(option, file, "a file this process can write (its directory or the file is not writable)");
}

OutDir::OutDir(std::string dir, OutDirSpec spec) : dir_(std::move(dir)), spec_(std::move(spec)) {
  const std::string writable = "a directory that can be created and written";
  if (dir_.empty()) throw InvalidParameter("out", "(empty)", writable);
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) throw InvalidParameter("out", dir_, writable);
  const std::string lock_path = (fs::path(dir_) / kLock).string();
  lock_fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw InvalidParameter("out", dir_, writable + " (" + std::strerror(errno) + ")");
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    bool ok = false;
    std::string holder = slurp(lock_path, ok);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InvalidParameter("out", dir_,
                           "a directory no other run is writing (locked by pid " + (holder.empty() ? "?" : holder) +
                               " through " + lock_path + ")");
  }
  if (::ftruncate(lock_fd_, 0) == 0) write_all(lock_fd_, std::to_string(::getpid()) + "\n", lock_path);
  try {
    const fs::path mpath = fs::path(dir_) / kManifest;
    bool has_manifest = false;
    const std::string mtext = slurp(mpath, has_manifest);
    if (has_manifest) {
      nlohmann::json old = nlohmann::json::parse(mtext, nullptr, false);
      const bool same_kind = manifest_text(old, "kind") == spec_.kind;
      const bool same_run = same_kind && (spec_.identity.empty() || manifest_text(old, "identity") == spec_.identity);
      if (same_run && spec_.resume) {
        // An interrupted run continues: its files (and their digests) stay until rewritten.
        for (const auto& [rel, sha] : listed_files(old, dir_))
          if (!sha.empty()) files_[rel] = sha;
      } else if (same_run) {
        // A rerun of the same run: drop what the old run wrote, so nothing stale stays.
        for (const auto& [rel, sha] : listed_files(old, dir_)) {
          fs::remove(fs::path(dir_) / rel, ec);
          const fs::path parent = (fs::path(dir_) / rel).parent_path();
          if (parent != fs::path(dir_) && fs::is_directory(parent) && fs::is_empty(parent)) fs::remove(parent, ec);
        }
        fs::remove(mpath, ec);
      } else if (spec_.force) {
        clear_dir(dir_);
      } else {
        const std::string held = old.is_object() ? describe_manifest(old) : "an unreadable manifest.json";
        throw InvalidParameter("out", dir_,
                               "a directory without another run; it holds " + held + ", not " + spec_.describe +
                                   " (another --out, or --force to clear it)");
      }
    } else {
      std::vector<std::string> others;
      for (const auto& e : fs::directory_iterator(dir_))
        if (e.path().filename() != kLock) others.push_back(e.path().filename().string());
      if (!others.empty()) {
        if (!spec_.force)
          throw InvalidParameter("out", dir_,
                                 "an empty directory or one holding an ftaudit run with a manifest.json; it holds " +
                                     std::to_string(others.size()) + " other entries (e.g. " + others.front() +
                                     "); another --out, or --force to clear it");
        clear_dir(dir_);
      }
    }
    write_manifest("running", nlohmann::json::object());
  } catch (...) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw;
  }
}

OutDir::~OutDir() {
  if (lock_fd_ < 0) return;
  if (!finished_) {
    try {
      write_manifest("failed", nlohmann::json::object());
    } catch (...) {
    }
  }
  ::close(lock_fd_);
}

void OutDir::write(const std::string& rel, const std::string& text) {
  const fs::path target = fs::path(dir_) / rel;
  fs::create_directories(target.parent_path());
  atomic_write(target, text);
  files_[rel] = sha256_hex(text);
}

std::string OutDir::temp_for(const std::string& rel) {
  const fs::path target = fs::path(dir_) / rel;
  fs::create_directories(target.parent_path());
  return make_temp(target);
}

void OutDir::commit(const std::string& rel, const std::string& tmp) {
  const fs::path target = fs::path(dir_) / rel;
  std::string sha;
  if (!file_digest(tmp, sha)) throw CommandFailed("cannot read back " + tmp);
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) throw CommandFailed("cannot rename " + tmp + " to " + target.string() + ": " + ec.message());
  files_[rel] = sha;
}

void OutDir::record(const std::string& rel) {
  std::string sha;
  if (!file_digest(fs::path(dir_) / rel, sha)) throw CommandFailed("cannot read back " + dir_ + "/" + rel);
  files_[rel] = sha;
}

void OutDir::forget(const std::string& rel) {
  files_.erase(rel);
}

void OutDir::rename_into(const std::string& from, const std::string& to) {
  const fs::path a = fs::path(dir_) / from, b = fs::path(dir_) / to;
  std::string sha;
  if (!file_digest(a, sha)) throw CommandFailed("cannot read back " + a.string());
  std::error_code ec;
  fs::create_directories(b.parent_path(), ec);
  fs::rename(a, b, ec);
  if (ec) throw CommandFailed("cannot rename " + a.string() + " to " + b.string() + ": " + ec.message());
  files_.erase(from);
  files_[to] = sha;
}

void OutDir::checkpoint(const nlohmann::json& extra) {
  write_manifest("running", extra);
}

void OutDir::finish(const std::string& status, const nlohmann::json& extra) {
  write_manifest(status, extra);
  finished_ = true;
}

void OutDir::write_manifest(const std::string& status, const nlohmann::json& extra) {
  nlohmann::json m;
  m["kind"] = spec_.kind;
  m["status"] = status;
  m["identity"] = spec_.identity;
  m["describe"] = spec_.describe;
  m["command_line"] = command_line();
  m["scenario_sha256"] = spec_.scenario_sha256;
  m["seed"] = spec_.seed ? nlohmann::json(*spec_.seed) : nlohmann::json(nullptr);
  m["pid"] = ::getpid();
  m["files"] = nlohmann::json::object();
  for (const auto& [rel, sha] : files_) m["files"][rel] = sha;
  for (const auto& [k, v] : extra.items()) m[k] = v;
  m["provenance"] = provenance_json();
  atomic_write(fs::path(dir_) / kManifest, m.dump(2) + "\n");
}

void verify_manifest(const std::string& dir, const std::vector<std::string>& files) {
  fs::path base = dir;
  std::string prefix;
  bool ok = false;
  std::string mtext = slurp(base / kManifest, ok);
  if (!ok) {
    const fs::path abs = fs::absolute(base).lexically_normal();
    const fs::path norm = abs.filename().empty() ? abs.parent_path() : abs;
    mtext = slurp(norm.parent_path() / kManifest, ok);
    if (!ok) return;  // no manifest: a directory of an older version
    prefix = norm.filename().string() + "/";
    base = norm.parent_path();
  }
  const fs::path mpath = base / kManifest;
  const nlohmann::json m = nlohmann::json::parse(mtext, nullptr, false);
  if (!m.is_object() || !m.contains("files") || !m["files"].is_object())
    throw InvalidParameter(mpath.string(), "unreadable", "a manifest.json written by ftaudit");
  const std::string status = manifest_text(m, "status");
  for (const auto& f : files) {
    const std::string rel = prefix + f;
    const std::string where = (fs::path(dir) / f).string();
    if (!m["files"].contains(rel)) {
      if (!prefix.empty()) continue;  // the parent's manifest does not cover this subdirectory
      throw InvalidParameter(where, "not in " + mpath.string() + " (run status " + status + ")",
                             "a file of a complete run, listed in its manifest");
    }
    const nlohmann::json& listed = m["files"][rel];
    if (!listed.is_string())
      throw InvalidParameter(mpath.string() + ": files/" + rel, listed.dump(),
                             "a sha256 digest as a string, as in a manifest.json written by ftaudit");
    std::string got;
    if (!file_digest(fs::path(dir) / f, got))
      throw InvalidParameter(where, "missing", "the file " + mpath.string() + " lists");
    const std::string want = listed.get<std::string>();
    if (got != want)
      throw InvalidParameter(where, "sha256 " + got,
                             "sha256 " + want + " as " + mpath.string() + " records (the file changed after the run)");
  }
}

}  // namespace ftaudit
