// montecarlo/row_stream.hpp: streamed rows on disk and which of them a resume trusts.
#include "montecarlo/row_stream.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/core/error.hpp"

namespace mc = ftaudit::montecarlo;
namespace fs = std::filesystem;

namespace {

mc::SweepTable header() {
  mc::SweepTable t;
  t.set_keys = {"init.x1"};
  t.coord_names = {"e1"};
  t.metric_names = {"margin_e1", "events"};
  return t;
}

mc::SampleRecord row(std::uint64_t i) {
  return {i, {0.5 + double(i)}, {0.25 * double(i)}, {0.125, double(i % 7)}, "ok"};
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct TmpFile {
  std::string path = (fs::temp_directory_path() / ("ftaudit_rows_" + std::to_string(::getpid()) + ".csv")).string();
  ~TmpFile() { fs::remove(path); }
};

/// Writes rows [begin, begin + n) through RowFile, as a sweep does.
void write_rows(const std::string& path, std::uint64_t begin, std::uint64_t n) {
  mc::RowFile f(path, header(), true);
  for (std::uint64_t i = begin; i < begin + n; ++i) f.append(row(i));
  f.close();
}

mc::TrustedRows trusted(const std::string& path, std::uint64_t begin, std::vector<mc::SampleRecord>* out = nullptr) {
  return mc::read_trusted_rows(path, header(), begin, 1000, {}, [&](mc::SampleRecord&& r) {
    if (out) out->push_back(std::move(r));
  });
}

}  // namespace

TEST(RowStream, WrittenRowsAreTheCsvOfTheTable) {
  TmpFile f;
  write_rows(f.path, 10, 200);
  mc::SweepTable t = header();
  for (std::uint64_t i = 10; i < 210; ++i) t.rows.push_back(row(i));
  std::ostringstream want;
  mc::write_csv(want, t);
  EXPECT_EQ(slurp(f.path), want.str());
  std::vector<mc::SampleRecord> got;
  const auto tr = trusted(f.path, 10, &got);
  EXPECT_EQ(tr.rows, 200U);
  EXPECT_EQ(tr.bytes, want.str().size());
  EXPECT_FALSE(tr.torn);
  ASSERT_EQ(got.size(), 200U);
  EXPECT_EQ(got.back().index, 209U);
}

TEST(RowStream, ATornLastLineIsDiscardedAndTheFileContinuesFromTheLastCompleteRow) {
  TmpFile f;
  write_rows(f.path, 0, 50);
  const std::string whole = slurp(f.path);
  {
    std::ofstream out(f.path, std::ios::binary | std::ios::app);
    out << "50,50.5,12.";  // a kill in the middle of row 50
  }
  const auto tr = trusted(f.path, 0);
  EXPECT_EQ(tr.rows, 50U);
  EXPECT_TRUE(tr.torn);
  EXPECT_EQ(tr.bytes, whole.size());
  {
    mc::RowFile again(f.path, header(), false, tr.bytes);
    for (std::uint64_t i = 50; i < 60; ++i) again.append(row(i));
    again.close();
  }
  std::ostringstream want;
  mc::SweepTable t = header();
  for (std::uint64_t i = 0; i < 60; ++i) t.rows.push_back(row(i));
  mc::write_csv(want, t);
  EXPECT_EQ(slurp(f.path), want.str());
  // Mutated twin: the same text with its '\n' is a complete (but wrong) row: refused.
  {
    std::ofstream out(f.path, std::ios::binary | std::ios::app);
    out << "60,60.5,12.\n";
  }
  EXPECT_THROW(trusted(f.path, 0), ftaudit::InvalidParameter);
}

TEST(RowStream, AGapOrAWrongHeaderOrARefusedRowIsNamedNotSkipped) {
  TmpFile f;
  write_rows(f.path, 0, 5);
  std::string text = slurp(f.path);
  const auto p = text.find("\n3,");
  std::string gap = text.substr(0, p + 1) + text.substr(text.find('\n', p + 1) + 1);  // row 3 removed
  std::ofstream(f.path, std::ios::binary) << gap;
  try {
    trusted(f.path, 0);
    FAIL();
  } catch (const ftaudit::InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find(":5 index"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("next index of the slice, 3"), std::string::npos) << e.what();
  }
  std::ofstream(f.path, std::ios::binary) << "index,other,status\n0,1,ok\n";
  EXPECT_THROW(trusted(f.path, 0), ftaudit::InvalidParameter);
  write_rows(f.path, 0, 5);
  const mc::RowCheck no_ok = [](const mc::SweepTable&, const mc::SampleRecord& r, const std::string& where) {
    if (r.index == 2) throw ftaudit::InvalidParameter(where + " status", r.status, "not 2");
  };
  try {
    mc::read_trusted_rows(f.path, header(), 0, 100, no_ok, {});
    FAIL();
  } catch (const ftaudit::InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find(":4 status"), std::string::npos) << e.what();
  }
  // A file killed before its header was out holds no rows.
  std::ofstream(f.path, std::ios::binary) << "index,set:in";
  const auto tr = trusted(f.path, 0);
  EXPECT_EQ(tr.rows, 0U);
  EXPECT_EQ(tr.bytes, 0U);
}
