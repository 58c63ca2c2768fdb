// Writing a command's output without ever destroying a file (DESIGN.md, "Writing").
//   - An output that names the same file as one of the inputs is refused before anything
//     is opened (std::filesystem::equivalent: hard links and symlinks included).
//   - A regular file (or a path that does not exist yet) is written to a temporary file
//     beside it, `.NAME.raycert-PID-N`, and renamed into place by commit() only: a run
//     that fails, throws or is interrupted leaves the old file untouched. A symlink is
//     followed: the file it names is replaced, the link stays.
//   - "-" is standard output; any other path that exists and is not a regular file (a
//     device, a FIFO, a socket) is opened and written directly, and never removed or
//     renamed.
// The destructor of an uncommitted OutputFile removes its temporary file (never the
// target). SIGINT, SIGTERM and SIGHUP remove every live temporary file too, once
// remove_temporaries_on_signals() has been called (the command does it at start).
#pragma once

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace raycert {

class OutputFile {
 public:
  // `field` names the option in messages ("--out"); `inputs` are the paths the command
  // reads. Throws InputError on an output equal to an input, a directory, or a file that
  // cannot be created.
  OutputFile(const std::string& path, const std::vector<std::string>& inputs = {}, std::string field = "--out");
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  [[nodiscard]] std::ostream& stream() { return *out_; }
  // Flushes, checks that every write succeeded and puts the file in place. Throws
  // InputError naming the path when a write failed (the old file is then untouched).
  void commit();

  // True when the path is written through a temporary file (a regular file or a new one).
  [[nodiscard]] bool atomic() const { return !temp_.empty(); }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_, field_;
  std::filesystem::path target_, temp_;
  std::ofstream file_;
  std::ostream* out_ = nullptr;
  bool committed_ = false;
  int slot_ = -1;  // the signal handler's record of temp_
};

// Throws InputError(field) when `output` names the same existing file as any of `inputs`.
void refuse_output_equal_to_input(const std::string& output, const std::vector<std::string>& inputs,
                                  const std::string& field);

// Creates `dir` (and its parents) if needed and checks that a file can be created in it;
// throws InputError(field) otherwise. For a campaign's --out-dir, before the campaign runs.
void prepare_output_dir(const std::filesystem::path& dir, const std::string& field);

// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove the live temporary files of
// every OutputFile and then die of the same signal (the exit status a shell expects).
void remove_temporaries_on_signals();

}  // namespace raycert
