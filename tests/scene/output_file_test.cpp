// OutputFile: a failed or unfinished write never touches the old file and leaves no
// temporary one; output = input is refused; a FIFO is written directly and never removed.
#include "raycert/scene/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "raycert/core/error.h"

namespace raycert {
namespace {
namespace fs = std::filesystem;

class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("raycert_output_file_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  static void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }
  // every entry of the directory but the named files
  [[nodiscard]] int others(std::initializer_list<std::string> names) const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) {
      bool named = false;
      for (const auto& k : names) named = named || e.path().filename() == k;
      n += !named;
    }
    return n;
  }
  fs::path dir_;
};

TEST_F(OutputFileTest, CommitReplacesTheFileAndLeavesNoTemporary) {
  const fs::path p = dir_ / "out.csv";
  write(p, "old\n");
  {
    OutputFile f(p.string());
    EXPECT_TRUE(f.atomic());
    f.stream() << "new\n";
    EXPECT_EQ(read(p), "old\n");  // nothing reaches the target before commit
    f.commit();
  }
  EXPECT_EQ(read(p), "new\n");
  EXPECT_EQ(others({"out.csv"}), 0);
}

TEST_F(OutputFileTest, NoCommitKeepsTheOldFileAndRemovesTheTemporary) {
  const fs::path p = dir_ / "out.csv";
  write(p, "old\n");
  {
    OutputFile f(p.string());
    f.stream() << "partial row,1,2";
    EXPECT_EQ(others({"out.csv"}), 1);  // the temporary file, beside the target
  }
  EXPECT_EQ(read(p), "old\n");
  EXPECT_EQ(others({"out.csv"}), 0);
  {
    OutputFile f((dir_ / "new.csv").string());
    f.stream() << "partial";
  }
  EXPECT_FALSE(fs::exists(dir_ / "new.csv"));
  EXPECT_EQ(others({"out.csv"}), 0);
}

TEST_F(OutputFileTest, KeepsTheExistingFilesPermissions) {
  const fs::path p = dir_ / "out.csv";
  write(p, "old\n");
  fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  OutputFile f(p.string());
  f.stream() << "new\n";
  f.commit();
  EXPECT_EQ(fs::status(p).permissions(), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST_F(OutputFileTest, RefusesAnInputByNameLinkOrHardLink) {
  const fs::path in = dir_ / "rays.csv";
  write(in, "ray,ox\n");
  fs::create_symlink(in, dir_ / "sym.csv");
  fs::create_hard_link(in, dir_ / "hard.csv");
  for (const fs::path& out : {in, dir_ / "sym.csv", dir_ / "hard.csv", dir_ / "." / "rays.csv"}) {
    try {
      OutputFile f(out.string(), {"unrelated.json", in.string()}, "--out");
      ADD_FAILURE() << out << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--out");
      EXPECT_NE(std::string(e.what()).find("is also an input"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(read(in), "ray,ox\n");
  // a different file is fine
  EXPECT_NO_THROW(OutputFile((dir_ / "hits.csv").string(), {in.string()}));
}

TEST_F(OutputFileTest, ADirectoryIsAnError) {
  EXPECT_THROW(OutputFile(dir_.string()), InputError);
  EXPECT_THROW(OutputFile((dir_ / "no_such_dir" / "out.csv").string()), InputError);
  EXPECT_THROW(OutputFile(""), InputError);
}

TEST_F(OutputFileTest, AFifoIsWrittenDirectlyAndNeverRemoved) {
  const fs::path p = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  const int reader = ::open(p.c_str(), O_RDONLY | O_NONBLOCK);  // so that opening for writing does not block
  ASSERT_GE(reader, 0);
  {
    OutputFile f(p.string());
    EXPECT_FALSE(f.atomic());
    f.stream() << "row\n";
    f.stream().flush();
    char buf[16] = {};
    EXPECT_EQ(::read(reader, buf, sizeof buf), 4);
    EXPECT_EQ(std::string(buf, 4), "row\n");
  }  // not committed: a FIFO is still not removed
  ::close(reader);
  struct stat st {};
  ASSERT_EQ(::lstat(p.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(others({"pipe"}), 0);
}

TEST_F(OutputFileTest, PrepareOutputDirCreatesAndChecks) {
  const fs::path d = dir_ / "a" / "b";
  EXPECT_NO_THROW(prepare_output_dir(d, "--out-dir"));
  EXPECT_TRUE(fs::is_directory(d));
  EXPECT_EQ(others({"a"}), 0);
  write(dir_ / "file", "x");
  try {
    prepare_output_dir(dir_ / "file", "--out-dir");
    ADD_FAILURE() << "a file accepted as --out-dir";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--out-dir");
  }
  EXPECT_THROW(prepare_output_dir(dir_ / "file" / "sub", "--out-dir"), InputError);
}

}  // namespace
}  // namespace raycert
