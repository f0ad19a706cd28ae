#pragma once
// A run owns its --out folder: an exclusive lock while it runs, and no results of an
// earlier run beside its own (docs/file-formats.md, "A run's folder").
#include <string>
#include <vector>

namespace pendular::app {

/// Holds an flock(LOCK_EX) on DIR/.run.lock (which holds the holder's pid) for its
/// lifetime. The lock file itself stays: removing it would let a third run lock a new
/// file while the second still holds the old one.
class RunFolderLock {
public:
  /// Takes the lock or returns an error message (empty on success) naming the folder and,
  /// when the lock is taken, the pid of the run holding it.
  std::string acquire(const std::string& dir);
  ~RunFolderLock();
  RunFolderLock() = default;
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

private:
  int fd_ = -1;
};

/// Removes what an earlier run left in `dir`: run.h5, run.failed.h5, run.pvd, vtk/ (with
/// any vtk/*.part), every `*.part` in dir, and the state file `state_file` when it is a
/// plain name in dir and not `keep` (the --from input). run.log, scene.toml and
/// .run.lock stay. Returns the names removed; throws std::filesystem::filesystem_error
/// when one cannot be removed.
std::vector<std::string> remove_stale_outputs(const std::string& dir, const std::string& state_file,
                                              const std::string& keep);

} // namespace pendular::app
