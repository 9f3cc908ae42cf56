#pragma once
// An output directory that one run owns: results of two runs never mix.
//
// - Lock: DIR/.ftaudit.lock, flock(LOCK_EX | LOCK_NB) held for the life of the OutDir;
//   the holder writes its pid there. A second run on the same DIR is refused
//   (InvalidParameter, exit 2) naming the holder's pid. The kernel drops the lock when the
//   process dies, so a killed run never leaves the directory locked.
// - Ownership: DIR/manifest.json names the kind of run (simulate | sweep | observer |
//   merge | falsify) and its identity (the sha256 of what defines it: sweep.json and
//   scenario.toml for a sweep; empty for simulate, where any simulate may replace another).
//   A directory holding another kind of run, a different run, or files without a manifest
//   is refused unless force, which clears it first. A rerun of the same run first removes
//   the files the old manifest lists (no stale baseline/ beside new rows); a manifest that
//   lists a path outside DIR (absolute, or through ..) is refused before anything is removed.
// - Files: written to a unique temporary in the target's directory (mkstemp) and renamed
//   atomically; their sha256 digests go into the manifest.
// - manifest.json: written when the directory is taken (status "running") and last, by
//   finish(status): command line (/proc/self/cmdline), scenario digest, seed, files with
//   digests, status complete | interrupted | failed. An OutDir destroyed without finish()
//   (an exception) writes status "failed".
// verify_manifest() checks files read back (--replay, merge) against the digests.
// check_output_file() probes, before any work, that an output file a command writes outside an
// OutDir (certify --tube, --boxes-csv) can be written, and refuses it naming the option (exit 2).
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ftaudit {

struct OutDirSpec {
  std::string kind;             ///< simulate | sweep | observer | merge | falsify
  std::string identity;         ///< "" = any run of this kind may replace the directory's run
  std::string scenario_sha256;  ///< of scenario.toml
  std::optional<std::uint64_t> seed;
  std::string describe;  ///< one line for refusals, e.g. "sweep n=200 seed=11 shard 0/1"
  bool force = false;    ///< clear a directory holding something else instead of refusing
  bool resume = false;   ///< the same run continues: keep the files it holds
};

class OutDir {
 public:
  /// Creates DIR (and parents), takes its lock and checks what it holds. Throws
  /// InvalidParameter("out", DIR, ...) when it cannot be created or written, another process
  /// holds it, or it holds another run (unless spec.force).
  OutDir(std::string dir, OutDirSpec spec);
  ~OutDir();
  OutDir(const OutDir&) = delete;
  OutDir& operator=(const OutDir&) = delete;

  const std::string& path() const { return dir_; }
  /// DIR/rel, written atomically (unique temporary + rename); its digest is recorded.
  void write(const std::string& rel, const std::string& text);
  /// A unique temporary for DIR/rel, for writers that take a path; then commit(rel, tmp).
  std::string temp_for(const std::string& rel);
  void commit(const std::string& rel, const std::string& tmp);
  /// Records the digest of DIR/rel as it is now (a file the run streamed itself; read in
  /// blocks, constant memory), or drops it from the manifest (forget).
  void record(const std::string& rel);
  void forget(const std::string& rel);
  /// Renames DIR/from to DIR/to (atomic, same file system) and records the digest under to.
  void rename_into(const std::string& from, const std::string& to);
  /// Rewrites manifest.json while the run goes on (status "running" and the files so far),
  /// so a run killed later leaves a manifest that lists what it had written.
  void checkpoint(const nlohmann::json& extra = nlohmann::json::object());
  /// Writes manifest.json with the status (complete | interrupted | failed) and extra fields.
  void finish(const std::string& status, const nlohmann::json& extra = nlohmann::json::object());

 private:
  void write_manifest(const std::string& status, const nlohmann::json& extra);
  std::string dir_;
  OutDirSpec spec_;
  int lock_fd_ = -1;
  bool finished_ = false;
  std::map<std::string, std::string> files_;  ///< rel path -> sha256
};

/// Checks DIR/<file> against the digests of DIR/manifest.json (or of the parent's manifest,
/// as <DIR name>/<file>, for DIR/baseline and DIR/montecarlo). Throws InvalidParameter naming
/// the file when a digest differs or a listed run did not complete. Without a manifest
/// (directories of older versions) there is nothing to check.
void verify_manifest(const std::string& dir, const std::vector<std::string>& files);

/// The string field key of a manifest (or fallback where m is not an object, lacks key or holds
/// something else there): manifests are read from disk, and one edited by hand must give a
/// refusal, not an exception of the JSON library.
std::string manifest_text(const nlohmann::json& m, const char* key, const std::string& fallback = "");

/// Writes path through a unique temporary next to it (mkstemp) and an atomic rename.
void write_file_atomically(const std::string& path, const std::string& text);

/// An output file named by `option` (e.g. "--tube") must be writable before any work: a file
/// (not a directory) in an existing directory where a file can be created (probed with a
/// temporary file that is removed at once: permission bits do not tell for root or for /proc)
/// and, if it exists, opened for writing. Throws InvalidParameter(option, file, ...) otherwise
/// (exit 2 naming the option); leaves nothing behind.
void check_output_file(const char* option, const std::string& file);

/// sha256 of scenario text and the like: a digest of a string.
std::string digest_of(const std::string& text);

}  // namespace ftaudit
