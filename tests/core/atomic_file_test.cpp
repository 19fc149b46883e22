// AtomicFile / AppendFile / read_input_file: whole or absent, every write
// checked, inputs bounded.

#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "frate/atomic_file.hpp"
#include "frate/errors.hpp"
#include "support/command.hpp"

namespace fs = std::filesystem;

namespace frate {
namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("frate_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::size_t entries(const fs::path& d) {
  std::size_t n = 0;
  for (auto it = fs::directory_iterator(d); it != fs::directory_iterator(); ++it) ++n;
  return n;
}

template <typename F>
std::string io_error_of(F&& f) {
  try {
    f();
  } catch (const IoError& e) {
    return e.what();
  }
  return "(no IoError)";
}

TEST(AtomicFile, CommitRenamesTheWholeFileAndLeavesNoTemporary) {
  const fs::path d = fresh_dir("commit");
  {
    AtomicFile f(d / "out.txt", true);
    f.stream() << "one\n";
    f.write("two\n");
    EXPECT_FALSE(fs::exists(d / "out.txt"));  // not there until whole
    EXPECT_TRUE(fs::exists(f.temporary()));
    f.commit();
  }
  EXPECT_EQ(testing::slurp(d / "out.txt"), "one\ntwo\n");
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicFile, WithoutCommitTheOldFileStaysAndTheTemporaryGoes) {
  const fs::path d = fresh_dir("abandon");
  write_file_atomically(d / "out.txt", "old\n");
  {
    AtomicFile f(d / "out.txt");
    f.stream() << std::string(200000, 'x');  // more than the buffer: bytes reach the temporary
  }
  EXPECT_EQ(testing::slurp(d / "out.txt"), "old\n");
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicFile, AFolderThatDoesNotExistIsAnIoErrorNamingFileAndReason) {
  const fs::path p = fs::temp_directory_path() / "frate_no_such_dir_xyz" / "a.csv";
  EXPECT_EQ(io_error_of([&] { AtomicFile f(p); }),
            "cannot write " + p.string() + ": No such file or directory");
}

// a small tmpfs is a full disk; skipped where mounting is not allowed
TEST(AtomicFile, AFullDiskIsAnIoErrorAndLeavesNothing) {
  const fs::path d = fresh_dir("full");
  if (::mount("tmpfs", d.c_str(), "tmpfs", 0, "size=64k") != 0) {
    fs::remove_all(d);
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  }
  const std::string msg = io_error_of([&] {
    AtomicFile f(d / "big.csv");
    for (int i = 0; i < 1000; ++i) f.stream() << std::string(1000, 'x') << '\n';
    f.commit();
  });
  EXPECT_EQ(msg, "cannot write " + (d / "big.csv").string() + ": No space left on device");
  EXPECT_EQ(entries(d), 0u);
  // an append that does not fit is reported too
  const std::string app = io_error_of([&] {
    AppendFile a(d / "rows.csv");
    for (int i = 0; i < 1000; ++i) a.append(std::string(1000, 'y'));
  });
  EXPECT_EQ(app, "cannot write " + (d / "rows.csv").string() + ": No space left on device");
  ::umount(d.c_str());
  fs::remove_all(d);
}

TEST(AppendFile, AppendsWholeRowsAtOnce) {
  const fs::path d = fresh_dir("append");
  {
    AppendFile a(d / "rows.csv");
    a.append("1,a\n");
    EXPECT_EQ(testing::slurp(d / "rows.csv"), "1,a\n");  // written through, no buffer
    a.append("2,b\n");
    a.close();
  }
  {
    AppendFile a(d / "rows.csv");
    a.append("3,c\n");
  }
  EXPECT_EQ(testing::slurp(d / "rows.csv"), "1,a\n2,b\n3,c\n");
  fs::remove_all(d);
}

TEST(ReadInputFile, ReadsARegularFile) {
  const fs::path d = fresh_dir("read");
  write_file_atomically(d / "deck.nml", "$CONTRL $\n");
  EXPECT_EQ(read_input_file((d / "deck.nml").string(), "deck"), "$CONTRL $\n");
  write_file_atomically(d / "empty.nml", "");
  EXPECT_EQ(read_input_file((d / "empty.nml").string(), "deck"), "");
  fs::remove_all(d);
}

TEST(ReadInputFile, RefusesDevicesFifosDirectoriesAndMissingFiles) {
  EXPECT_EQ(io_error_of([] { read_input_file("/dev/zero", "deck"); }),
            "cannot read deck '/dev/zero': it is a character device, not a regular file");
  EXPECT_EQ(io_error_of([] { read_input_file("/tmp", "study"); }), "cannot read study '/tmp': it is a directory");
  EXPECT_EQ(io_error_of([] { read_input_file("/no/such/deck.nml", "deck"); }),
            "cannot read deck '/no/such/deck.nml': No such file or directory");
  const fs::path d = fresh_dir("fifo");
  const fs::path fifo = d / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // must return at once, not wait for a writer
  EXPECT_EQ(io_error_of([&] { read_input_file(fifo.string(), "deck"); }),
            "cannot read deck '" + fifo.string() + "': it is a FIFO (a pipe), not a regular file");
  fs::remove_all(d);
}

TEST(ReadInputFile, RefusesAFileAbove64MB) {
  const fs::path d = fresh_dir("big");
  const fs::path p = d / "big.nml";
  { std::ofstream f(p); }
  fs::resize_file(p, k_max_input_bytes + 1);  // sparse: no disk used
  EXPECT_EQ(io_error_of([&] { read_input_file(p.string(), "deck"); }),
            "cannot read deck '" + p.string() + "': it is larger than 64 MB, the most frate reads");
  fs::resize_file(p, k_max_input_bytes);  // exactly the limit is accepted
  EXPECT_EQ(read_input_file(p.string(), "deck").size(), k_max_input_bytes);
  fs::remove_all(d);
}

}  // namespace
}  // namespace frate
