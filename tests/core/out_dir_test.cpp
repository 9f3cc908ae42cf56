// src/core/sha256.hpp and src/core/out_dir.hpp: digests, the lock, ownership, the manifest, the
// writability probe of an output file.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "src/core/error.hpp"
#include "src/core/out_dir.hpp"
#include "src/core/sha256.hpp"

namespace fs = std::filesystem;
using ftaudit::OutDir;
using ftaudit::OutDirSpec;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ftaudit_out_dir_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  return d;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
OutDirSpec spec(const std::string& kind, const std::string& id, bool force = false) {
  OutDirSpec s;
  s.kind = kind;
  s.identity = id;
  s.describe = kind + " " + id;
  s.force = force;
  return s;
}
}  // namespace

TEST(Sha256, KnownVectors) {  // FIPS 180-4 examples
  EXPECT_EQ(ftaudit::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(ftaudit::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(ftaudit::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  {
    // Incremental: any split of the input gives the digest of the whole.
    const std::string text(1000, 'q');
    for (std::size_t cut : {0UL, 1UL, 55UL, 56UL, 63UL, 64UL, 65UL, 500UL, 999UL, 1000UL}) {
      ftaudit::Sha256 h;
      h.update(std::string_view(text).substr(0, cut));
      h.update(std::string_view(text).substr(cut));
      EXPECT_EQ(h.hex(), ftaudit::sha256_hex(text)) << cut;
    }
  }
  EXPECT_EQ(ftaudit::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(OutDir, WritesFilesAndAManifestWithTheirDigestsLast) {
  const fs::path d = fresh("ok");
  {
    OutDir o(d.string(), spec("sweep", "A"));
    o.write("samples.csv", "index\n");
    o.write("baseline/summary.json", "{}\n");
    o.finish("complete");
  }
  const auto m = nlohmann::json::parse(slurp(d / "manifest.json"));
  EXPECT_EQ(m["status"], "complete");
  EXPECT_EQ(m["files"]["samples.csv"], ftaudit::sha256_hex("index\n"));
  EXPECT_EQ(m["files"]["baseline/summary.json"], ftaudit::sha256_hex("{}\n"));
  EXPECT_NO_THROW(ftaudit::verify_manifest(d.string(), {"samples.csv"}));
  EXPECT_NO_THROW(ftaudit::verify_manifest((d / "baseline").string(), {"summary.json"}));
  // Mutated twin: a file changed after the run is refused, naming it.
  std::ofstream(d / "samples.csv", std::ios::app) << "0\n";
  try {
    ftaudit::verify_manifest(d.string(), {"samples.csv"});
    ADD_FAILURE() << "an edited file passed";
  } catch (const ftaudit::InvalidParameter& e) {
    EXPECT_EQ(e.field(), (d / "samples.csv").string());
  }
}

TEST(OutDir, AnExceptionLeavesAFailedManifest) {
  const fs::path d = fresh("failed");
  try {
    OutDir o(d.string(), spec("sweep", "A"));
    o.write("samples.csv", "index\n");
    throw std::runtime_error("boom");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "manifest.json"))["status"], "failed");
}

TEST(OutDir, RefusesAHeldLockNamingThePid) {
  const fs::path d = fresh("locked");
  OutDir first(d.string(), spec("sweep", "A"));
  try {
    OutDir second(d.string(), spec("sweep", "A"));
    ADD_FAILURE() << "two owners";
  } catch (const ftaudit::InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("locked by pid " + std::to_string(::getpid())), std::string::npos) << e.what();
  }
}

TEST(OutDir, RefusesAnotherRunUnlessForcedAndClearsStaleFilesOfARerun) {
  const fs::path d = fresh("owner");
  {
    OutDir o(d.string(), spec("sweep", "A"));
    o.write("baseline/samples.csv", "x\n");
    o.write("samples.csv", "x\n");
    o.finish("complete");
  }
  EXPECT_THROW(OutDir(d.string(), spec("sweep", "B")), ftaudit::InvalidParameter);    // a different sweep
  EXPECT_THROW(OutDir(d.string(), spec("simulate", "")), ftaudit::InvalidParameter);  // another kind
  {
    OutDir rerun(d.string(), spec("sweep", "A"));  // the same sweep again: its old files go
    EXPECT_FALSE(fs::exists(d / "baseline"));
    EXPECT_FALSE(fs::exists(d / "samples.csv"));
    rerun.finish("complete");
  }
  std::ofstream(d / "mine.txt") << "user file\n";
  {
    OutDir forced(d.string(), spec("simulate", "", true));
    forced.finish("complete");
  }
  EXPECT_FALSE(fs::exists(d / "mine.txt"));
  const fs::path other = fresh("foreign");
  fs::create_directories(other);
  std::ofstream(other / "notes.txt") << "x\n";
  EXPECT_THROW(OutDir(other.string(), spec("simulate", "")), ftaudit::InvalidParameter);  // files without a manifest
}

TEST(OutDir, ARerunRemovesNothingOutsideItsDirectoryWhateverItsManifestLists) {
  // A rerun removes the files its old manifest lists. A manifest that lists a path outside the
  // directory (edited, or of another tool) is refused before anything is removed.
  const fs::path d = fresh("escape"), victim = fresh("victim");
  fs::create_directories(d);
  fs::create_directories(victim);
  std::ofstream(victim / "precious.txt") << "keep\n";
  const std::string outside = (fs::path("..") / victim.filename() / "precious.txt").string();
  for (const std::string& rel : {outside, victim.string() + "/precious.txt"}) {
    std::ofstream(d / "manifest.json") << nlohmann::json{{"kind", "simulate"}, {"files", {{rel, "0"}}}}.dump();
    EXPECT_THROW(OutDir(d.string(), spec("simulate", "")), ftaudit::InvalidParameter) << rel;
    EXPECT_TRUE(fs::exists(victim / "precious.txt")) << rel;
  }
}

TEST(OutDir, AManifestWithFieldsOfAnotherTypeIsRefusedNotThrownThrough) {
  const fs::path d = fresh("typed");
  fs::create_directories(d);
  for (const char* text : {R"({"kind": 5})", R"({"kind": "simulate", "identity": [1]})", R"([1, 2])"}) {
    std::ofstream(d / "manifest.json") << text;
    EXPECT_THROW(OutDir(d.string(), spec("sweep", "A")), ftaudit::InvalidParameter) << text;
  }
  std::ofstream(d / "manifest.json") << R"({"kind": "sweep", "files": {"a.txt": 5}})";
  std::ofstream(d / "a.txt") << "x\n";
  try {
    ftaudit::verify_manifest(d.string(), {"a.txt"});
    ADD_FAILURE() << "a digest that is not a string was accepted";
  } catch (const ftaudit::InvalidParameter& e) {
    EXPECT_NE(e.field().find("files/a.txt"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ftaudit::manifest_text(nlohmann::json{{"kind", 5}}, "kind", "?"), "?");
  EXPECT_EQ(ftaudit::manifest_text(nlohmann::json{{"kind", "sweep"}}, "kind"), "sweep");
}

TEST(CheckOutputFile, AcceptsAWritablePathAndLeavesNothingBehind) {
  const fs::path d = fresh("probe");
  fs::create_directories(d);
  EXPECT_NO_THROW(ftaudit::check_output_file("--tube", (d / "tube.csv").string()));
  EXPECT_TRUE(fs::is_empty(d));              // neither the file nor the probe's temporary
  std::ofstream(d / "old.csv") << "kept\n";  // an existing file it may overwrite later
  EXPECT_NO_THROW(ftaudit::check_output_file("--tube", (d / "old.csv").string()));
  EXPECT_EQ(slurp(d / "old.csv"), "kept\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(CheckOutputFile, TwinRefusesAnUnwritablePathNamingTheOption) {
  // /proc takes no new files, even from root (permission bits would not tell)
  try {
    ftaudit::check_output_file("--tube", "/proc/ftaudit_tube.csv");
    ADD_FAILURE() << "an unwritable path accepted";
  } catch (const ftaudit::InvalidParameter& e) {
    EXPECT_EQ(e.field(), "--tube");
    EXPECT_EQ(e.value(), "/proc/ftaudit_tube.csv");
    EXPECT_NE(e.allowed().find("can write"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists("/proc/ftaudit_tube.csv"));
  const fs::path d = fresh("probe_twin");
  fs::create_directories(d);
  try {
    ftaudit::check_output_file("--boxes-csv", (d / "missing" / "boxes.csv").string());
    ADD_FAILURE() << "a file in a missing directory accepted";
  } catch (const ftaudit::InvalidParameter& e) {
    EXPECT_EQ(e.field(), "--boxes-csv");
    EXPECT_EQ(e.allowed(), "a file in an existing directory");
  }
  EXPECT_THROW(ftaudit::check_output_file("--boxes-csv", d.string()), ftaudit::InvalidParameter);  // a directory
  EXPECT_TRUE(fs::is_empty(d));
}
