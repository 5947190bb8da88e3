#pragma once
// One writer per results folder. Two `columba bench` on the same --out would both append every
// run (320 lines for 160 runs, which a later table would count twice), so the writer holds an
// exclusive flock(2) on DIR/.lock for as long as it runs; a second one is refused at once with the
// holder's pid and host, which the lock file records. The kernel drops the lock when the holder
// exits, however it exits (SIGKILL included), so a stale lock never blocks a resume.

#include <filesystem>

namespace columba::campaign {

class FolderLock {
 public:
  // Creates the folder if needed and takes its lock; a usage error naming the folder and the
  // holder when another process has it.
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace columba::campaign
