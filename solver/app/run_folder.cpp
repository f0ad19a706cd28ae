#include "app/run_folder.hpp"
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <string_view>
#include <sys/file.h>
#include <unistd.h>

namespace pendular::app {

namespace fs = std::filesystem;

std::string RunFolderLock::acquire(const std::string& dir) {
  const std::string path = (fs::path(dir) / ".run.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    return "option '--out' = '" + dir + "' is not writable: cannot create " + path + ": " +
           std::strerror(errno);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char buf[32] = {};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    const std::string pid = n > 0 ? std::string(buf, std::size_t(n)) : std::string("unknown");
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK) return "cannot lock " + path + ": " + std::strerror(err);
    return "option '--out' = '" + dir + "' is in use by another run (pid " +
           pid.substr(0, pid.find('\n')) + ", lock " + path +
           "): allowed: a folder no other run is writing; wait for that run or choose another "
           "--out";
  }
  // The lock is ours: the holder's pid, for the refusal of a second run.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != ssize_t(pid.size()))
    return "option '--out' = '" + dir + "' is not writable: cannot write " + path + ": " +
           std::strerror(errno);
  return "";
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_); // releases the lock
}

std::vector<std::string> remove_stale_outputs(const std::string& dir, const std::string& state_file,
                                              const std::string& keep) {
  const fs::path d(dir);
  std::vector<fs::path> stale{d / "run.h5", d / "run.failed.h5", d / "run.pvd"};
  // Only a plain name inside dir: nothing outside the run's folder is ever removed.
  const fs::path state(state_file);
  std::error_code ec;
  if (!state_file.empty() && state == state.filename() && state != "." && state != ".." &&
      !(fs::exists(keep, ec) && fs::equivalent(d / state, keep, ec)))
    stale.push_back(d / state);
  for (const auto& entry : fs::directory_iterator(d)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 5 && std::string_view(name).substr(name.size() - 5) == ".part")
      stale.push_back(entry.path());
  }
  std::vector<std::string> removed;
  for (const fs::path& p : stale) {
    // A name that cannot exist (too long, say) has nothing to remove; the run itself then
    // fails on it with its own message.
    std::error_code absent;
    if (!fs::exists(fs::symlink_status(p, absent))) continue;
    fs::remove(p);
    removed.push_back(fs::relative(p, d).string());
  }
  if (fs::exists(d / "vtk")) {
    fs::remove_all(d / "vtk");
    removed.push_back("vtk/");
  }
  return removed;
}

} // namespace pendular::app
