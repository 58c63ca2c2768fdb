#include "raycert/scene/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "raycert/core/error.h"

namespace raycert {
namespace fs = std::filesystem;
namespace {

// The live temporary files, for the signal handler: a fixed table of owned C strings, so
// that the handler only loads pointers and calls unlink (both async-signal-safe).
constexpr int temp_slots = 64;
std::array<std::atomic<char*>, temp_slots> live_temps{};

int register_temp(const fs::path& p) {
  char* copy = strdup(p.c_str());
  if (copy == nullptr) return -1;
  for (int i = 0; i < temp_slots; ++i) {
    char* expected = nullptr;
    if (live_temps[i].compare_exchange_strong(expected, copy)) return i;
  }
  std::free(copy);  // table full: the file is still removed on failure, only not on a signal
  return -1;
}

void unregister_temp(int slot) {
  if (slot >= 0) std::free(live_temps[slot].exchange(nullptr));
}

extern "C" void remove_temps_and_die(int sig) {
  for (auto& slot : live_temps)
    if (const char* p = slot.load()) ::unlink(p);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

void refuse_output_equal_to_input(const std::string& output, const std::vector<std::string>& inputs,
                                  const std::string& field) {
  if (output.empty() || output == "-") return;
  std::error_code ec;
  if (!fs::exists(output, ec)) return;  // a file that does not exist is no input
  for (const std::string& in : inputs) {
    if (in.empty() || in == "-") continue;
    if (fs::equivalent(output, in, ec))
      throw InputError(field, "'" + output + "' is also an input (" + in + "): refusing to overwrite it");
  }
}

OutputFile::OutputFile(const std::string& path, const std::vector<std::string>& inputs, std::string field)
    : path_(path), field_(std::move(field)) {
  if (path.empty()) throw InputError(field_, "empty path");
  if (path == "-") {
    out_ = &std::cout;
    return;
  }
  refuse_output_equal_to_input(path, inputs, field_);
  std::error_code ec;
  // follow a symlink to the file it names: that file is replaced, the link stays
  target_ = fs::exists(path, ec) ? fs::canonical(path, ec) : fs::path(path);
  if (ec) throw InputError(field_, path + ": " + ec.message());
  const fs::file_status st = fs::status(target_, ec);
  if (fs::is_directory(st)) throw InputError(field_, path + ": is a directory");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    // a device, FIFO or socket: written directly, never removed or renamed
    file_.open(target_, std::ios::binary | std::ios::out);
    if (!file_) throw InputError(field_, path + ": cannot write: " + errno_text());
    out_ = &file_;
    return;
  }
  // a regular file or a new one: a temporary file beside it, created exclusively
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  const std::string base = "." + target_.filename().string() + ".raycert-" + std::to_string(::getpid()) + "-";
  for (int n = 0;; ++n) {
    fs::path candidate = dir / (base + std::to_string(n));
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      // keep an existing file's permissions; a new one gets 0666 less the umask (from open)
      struct stat old {};
      if (::stat(target_.c_str(), &old) == 0) ::fchmod(fd, old.st_mode & 07777);
      ::close(fd);
      temp_ = std::move(candidate);
      break;
    }
    if (errno != EEXIST || n > 1000) throw InputError(field_, path + ": cannot write: " + errno_text());
  }
  slot_ = register_temp(temp_);
  file_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    const std::string why = errno_text();
    fs::remove(temp_, ec);
    unregister_temp(slot_);
    throw InputError(field_, path + ": cannot write: " + why);
  }
  out_ = &file_;
}

OutputFile::~OutputFile() {
  if (!temp_.empty() && !committed_) {
    file_.close();
    std::error_code ec;
    fs::remove(temp_, ec);
  }
  unregister_temp(slot_);
}

void OutputFile::commit() {
  out_->flush();
  bool ok = static_cast<bool>(*out_);
  if (file_.is_open()) {
    file_.close();
    ok = ok && !file_.fail();
  }
  const std::string shown = path_ == "-" ? std::string("stdout") : path_;
  if (!ok) throw InputError(shown, "write failed");
  if (temp_.empty()) {
    committed_ = true;
    return;
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) throw InputError(shown, "cannot put the file in place: " + errno_text());
  committed_ = true;
}

void prepare_output_dir(const fs::path& dir, const std::string& field) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(field, dir.string() + ": cannot create: " + ec.message());
  if (!fs::is_directory(dir, ec)) throw InputError(field, dir.string() + ": not a directory");
  // a probe file shows that the directory is writable before hours of work
  const fs::path probe = dir / (".raycert-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw InputError(field, dir.string() + ": cannot write there: " + errno_text());
  ::close(fd);
  fs::remove(probe, ec);
}

void remove_temporaries_on_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_temps_and_die);
}

}  // namespace raycert
