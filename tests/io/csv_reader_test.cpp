// io/csv_reader: numbers, comments, one optional header, located errors.

#include "io/csv_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace floatsweep::io {
namespace {

class CsvReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("floatsweep_csv_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& text) {
    const auto p = (dir_ / "t.csv").string();
    std::ofstream(p) << text;
    return p;
  }
  core::InputError error_of(const std::string& path, std::size_t columns,
                            const core::SourceLocation& at = {}) {
    try {
      read_csv(path, columns, at);
    } catch (const core::InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no InputError";
    return core::InputError({}, "", "");
  }
  std::filesystem::path dir_;
};

TEST_F(CsvReader, NumbersCommentsAndHeader) {
  const auto p =
      write("# a comment\n\ntime, x , y\n0, 1.5, -2\n  # indented comment\n1,2e3,+3\r\n");
  const CsvTable t = read_csv(p, 3);
  EXPECT_EQ(t.header, (std::vector<std::string>{"time", "x", "y"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[0][2], -2.0);
  EXPECT_DOUBLE_EQ(t.rows[1][1], 2000.0);
  EXPECT_EQ(t.lines, (std::vector<int>{4, 6}));
  EXPECT_EQ(t.column(0), (std::vector<double>{0.0, 1.0}));
}

TEST_F(CsvReader, NoHeader) {
  const CsvTable t = read_csv(write("0,1\n2,3"), 2);
  EXPECT_TRUE(t.header.empty());
  EXPECT_EQ(t.rows.size(), 2u);
}

TEST_F(CsvReader, ShortRowIsLocatedInTheCsv) {
  const auto p = write("t,a,b\n0,1,2\n1,2\n");
  const auto e = error_of(p, 3, core::SourceLocation{"case.yaml", 7, 12, "bodies[0].loads[0]"});
  EXPECT_EQ(e.where().file, p);
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().key_path, "bodies[0].loads[0]");
  EXPECT_EQ(e.expected(), "3 numbers");
  EXPECT_EQ(e.found(), "2 values: '1,2'");
}

TEST_F(CsvReader, TextInADataRow) {
  const auto p = write("t,a\n0,1\n1, abc\n");
  const auto e = error_of(p, 2);
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 4);
  EXPECT_EQ(e.expected(), "2 numbers");
  EXPECT_EQ(e.found(), "'abc' (value 2 of '1, abc')");
}

TEST_F(CsvReader, OnlyOneHeader) {
  const auto e = error_of(write("t,a\nu,b\n0,1\n"), 2);
  EXPECT_EQ(e.where().line, 2);
}

TEST_F(CsvReader, HeaderWithTheWrongCount) {
  const auto e = error_of(write("t,a,b\n0,1\n"), 2);
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.expected(), "a header of 2 column names");
}

TEST_F(CsvReader, NoRows) {
  const auto e = error_of(write("# nothing\nt,a\n"), 2);
  EXPECT_EQ(e.where().line, 0);
  EXPECT_EQ(e.found(), "no data rows");
}

TEST_F(CsvReader, MissingFileIsLocatedAtTheKey) {
  const core::SourceLocation at{"case.yaml", 7, 12, "bodies[0].loads[0].time_series"};
  const auto missing = (dir_ / "missing.csv").string();
  const auto e = error_of(missing, 2, at);
  EXPECT_EQ(e.where().file, "case.yaml");
  EXPECT_EQ(e.where().line, 7);
  EXPECT_EQ(e.where().column, 12);
  EXPECT_EQ(e.expected(), "a readable CSV file");
  EXPECT_EQ(e.found(), "cannot open '" + missing + "'");
}

TEST_F(CsvReader, StrictlyIncreasingAndMinRows) {
  const CsvTable t = read_csv(write("time,x\n0,1\n5,2\n5,3\n"), 2);
  try {
    check_strictly_increasing(t, 0, "time (s)");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().line, 4);
    EXPECT_EQ(e.expected(), "time (s) strictly increasing (greater than 5 on line 3)");
    EXPECT_EQ(e.found(), "5");
  }
  EXPECT_THROW(check_min_rows(t, 4), core::InputError);
  EXPECT_NO_THROW(check_min_rows(t, 3));
}

}  // namespace
}  // namespace floatsweep::io
