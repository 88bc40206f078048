#include "gaitkit/util/staged_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc ≥ 2.28)
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "gaitkit/util/error.h"

namespace gaitkit {
namespace fs = std::filesystem;
namespace {

std::string SystemReason(int err) { return std::strerror(err); }

// gaitkit's own temporary names (util/atomic_file.cc, the overlay's writer): never carried.
bool IsGaitkitTemporary(const std::string& name) {
  return name.find(".tmp-gaitkit") != std::string::npos;
}

// True unless `pid` is certainly gone (kill(pid, 0) says no such process).
bool ProcessAlive(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

void FsyncPath(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) throw Error(path.string() + ": cannot be opened to sync: " + SystemReason(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // Some file systems cannot sync a folder (EINVAL); the data itself has been synced.
  if (rc != 0 && !(directory && err == EINVAL)) {
    throw Error(path.string() + ": cannot be synced to disk: " + SystemReason(err));
  }
}

// Hard-links (or copies) `from` into `to`, folders recursively.
void Carry(const fs::path& from, const fs::path& to, const fs::path& shown) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(from, ec);
  if (ec) throw Error(shown.string() + ": cannot be read: " + ec.message());
  if (fs::is_symlink(st)) {
    fs::copy_symlink(from, to, ec);
  } else if (fs::is_directory(st)) {
    fs::create_directory(to, ec);
    if (!ec) {
      for (const fs::directory_entry& e : fs::directory_iterator(from)) {
        Carry(e.path(), to / e.path().filename(), shown / e.path().filename());
      }
    }
  } else {
    fs::create_hard_link(from, to, ec);
    if (ec) {
      ec.clear();
      fs::copy_file(from, to, ec);
    }
  }
  if (ec) {
    throw Error(shown.string() + ": cannot be kept in the new output folder: " + ec.message() +
                " (disk full?)");
  }
}

void SyncTree(const fs::path& dir) {
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_symlink()) continue;
    if (e.is_regular_file()) FsyncPath(e.path(), false);
    if (e.is_directory()) FsyncPath(e.path(), true);
  }
  FsyncPath(dir, true);
}

}  // namespace

void CheckOutputsAbsent(const fs::path& dir, const std::vector<std::string>& names, bool force) {
  if (force) return;
  for (const std::string& name : names) {
    const fs::path p = dir / name;
    std::error_code ec;
    Check(!fs::exists(fs::symlink_status(p, ec)),
          p.string() + ": already exists; pass --force to overwrite it");
  }
}

std::string StagedFolder::StagingPrefix(const fs::path& dir) {
  return dir.filename().string() + ".gaitkit-staging-";
}

StagedFolder::StagedFolder(const fs::path& dir, const Keep& keep) : dir_(dir) {
  std::error_code ec;
  resolved_ = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  Check(!ec && !resolved_.filename().empty(),
        dir.string() + ": not a usable output folder name");
  const fs::path parent = resolved_.parent_path();
  fs::create_directories(parent, ec);
  Check(!ec, parent.string() + ": cannot create the output folder's parent: " + ec.message());
  const bool dir_exists = fs::exists(resolved_, ec);
  Check(!dir_exists || fs::is_directory(resolved_, ec),
        dir.string() + ": exists and is not a folder");

  // Staging folders of earlier runs into this DIR that were killed or crashed. A run killed
  // between the two renames of the fallback in Publish() left DIR missing and its old content
  // as `<staging>-previous`: that is put back first.
  const std::string prefix = StagingPrefix(resolved_);
  if (!dir_exists) {
    for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
      const std::string name = e.path().filename().string();
      const std::string suffix = "-previous";
      if (name.rfind(prefix, 0) == 0 && name.size() > suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        std::error_code ignored;
        fs::rename(e.path(), resolved_, ignored);
        break;
      }
    }
  }
  const bool had_dir = fs::exists(resolved_, ec);
  for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    std::size_t digits = 0;
    while (digits < rest.size() && std::isdigit(static_cast<unsigned char>(rest[digits])))
      ++digits;
    const long pid = digits ? std::stol(rest.substr(0, digits)) : 0;
    if (pid == static_cast<long>(::getpid()) || !ProcessAlive(pid)) {
      std::error_code ignored;
      fs::remove_all(e.path(), ignored);
    }
  }

  staging_ = parent / (prefix + std::to_string(::getpid()));
  fs::create_directory(staging_, ec);
  Check(!ec, staging_.string() + ": cannot create the staging folder for " + dir.string() + ": " +
                 ec.message());
  try {
    if (had_dir) {
      fs::permissions(staging_, fs::status(resolved_).permissions(), ec);
      for (const fs::directory_entry& e : fs::directory_iterator(resolved_)) {
        const std::string name = e.path().filename().string();
        if (IsGaitkitTemporary(name) || !keep(name)) continue;
        Carry(e.path(), staging_ / name, dir_ / name);
      }
    }
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
    throw;
  }
}

StagedFolder::~StagedFolder() {
  // A background writer still running writes into the staging folder: wait for it before the
  // folder goes (its error, if any, no longer matters: this run has already failed).
  for (auto& [name, job] : background_) {
    if (job.valid()) job.wait();
  }
  if (published_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

fs::path StagedFolder::StagingPath(const std::string& name) const { return staging_ / name; }
fs::path StagedFolder::FinalPath(const std::string& name) const { return dir_ / name; }

void StagedFolder::WriteFile(const std::string& name, std::string_view content) {
  const fs::path path = StagingPath(name);
  const std::string shown = FinalPath(name).string();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(shown + ": cannot be created: " + SystemReason(errno));
  const char* data = content.data();
  std::size_t left = content.size();
  int err = 0;
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : ENOSPC;
      break;
    }
    data += n, left -= static_cast<std::size_t>(n);
  }
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    throw Error(shown + ": write failed: " + SystemReason(err) + "; " + dir_.string() +
                " was left as it was");
  }
}

void StagedFolder::WriteInBackground(const std::string& name, std::function<void()> job) {
  Check(!background_.contains(name) && !background_seconds_.contains(name),
        FinalPath(name).string() + ": written twice in the background");
  background_[name] = std::async(std::launch::async, [job = std::move(job)] {
    const auto start = std::chrono::steady_clock::now();
    job();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  });
}

double StagedFolder::Await(const std::string& name_ref) {
  // A copy: `name_ref` may be the key of the node erased below (Publish passes one).
  const std::string name = name_ref;
  if (const auto done = background_seconds_.find(name); done != background_seconds_.end())
    return done->second;
  const auto running = background_.find(name);
  if (running == background_.end()) return 0;
  std::future<double> job = std::move(running->second);
  background_.erase(running);
  const double seconds = job.get();  // rethrows the job's error
  background_seconds_[name] = seconds;
  return seconds;
}

void StagedFolder::Publish() {
  while (!background_.empty()) Await(background_.begin()->first);
  SyncTree(staging_);
  std::error_code ec;
  const bool dir_exists = fs::exists(resolved_, ec);
  if (!dir_exists) {
    fs::rename(staging_, resolved_, ec);
    Check(!ec, dir_.string() + ": cannot move the finished outputs into place: " + ec.message());
  } else {
    // One atomic swap: DIR is the old folder or the new one at every instant.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, resolved_.c_str(), RENAME_EXCHANGE) !=
        0) {
      const int err = errno;
      if (err != EINVAL && err != ENOSYS && err != ENOTSUP) {
        throw Error(dir_.string() + ": cannot swap the finished outputs into place: " +
                    SystemReason(err) + "; " + dir_.string() + " was left as it was");
      }
      // A file system without RENAME_EXCHANGE: two renames. A kill between them leaves DIR
      // missing and the old folder as `<staging>-previous`, which the next run puts back.
      const fs::path previous = staging_.string() + "-previous";
      fs::rename(resolved_, previous, ec);
      Check(!ec, dir_.string() + ": cannot move the old outputs aside: " + ec.message());
      fs::rename(staging_, resolved_, ec);
      if (ec) {
        std::error_code ignored;
        fs::rename(previous, resolved_, ignored);
        throw Error(dir_.string() + ": cannot move the finished outputs into place: " +
                    ec.message());
      }
      fs::rename(previous, staging_, ec);  // removed below like the swapped-out folder
    }
  }
  published_ = true;
  FsyncPath(resolved_.parent_path(), true);
  // After the swap the staging name holds the previous DIR; a kill before this removal leaves
  // it to the next run's clean-up.
  std::error_code ignored;
  if (dir_exists) fs::remove_all(staging_, ignored);
}

}  // namespace gaitkit
