#pragma once

// Whole-folder atomicity for an output folder DIR (DESIGN.md §3, issue 17): a run writes every
// file into a staging folder beside DIR, named `DIR.gaitkit-staging-<pid>` so a user who sees
// one knows what it is, checks every write, and only then swaps the staging folder into
// DIR's place with one rename (renameat2 RENAME_EXCHANGE when DIR exists). A crash, a kill or
// a full disk before that rename leaves DIR exactly as it was; after it, DIR is wholly new.
// A staging folder left by a killed run (its pid no longer alive) is removed by the next run
// into the same DIR.
//
// A later stage adding its files to a folder an earlier stage wrote (`track` then `fit` into
// the same DIR) still works: the files of DIR that this run keeps are hard-linked into the
// staging folder (copied where the file system has no hard links), so they survive the swap
// unchanged and cost no space. Which files are kept is the caller's rule (`Keep`).

#include <filesystem>
#include <functional>
#include <future>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace gaitkit {

// Throws Error naming the first of `names` (file names inside `dir`) that already exists,
// with the --force hint, unless `force`. Cheap: call it before the work, to fail fast.
void CheckOutputsAbsent(const std::filesystem::path& dir, const std::vector<std::string>& names,
                        bool force);

class StagedFolder {
 public:
  // Whether an existing top-level entry of DIR (a file or a folder name) is carried into the
  // new DIR. Entries this run writes are never carried; nor are gaitkit's own temporary files
  // (`*.tmp-gaitkit*`) from an older version's interrupted run.
  using Keep = std::function<bool(const std::string& name)>;

  // Removes stale staging folders of DIR, creates this run's staging folder and carries over
  // the entries of an existing DIR that `keep` accepts. Throws Error (naming DIR) when DIR is
  // not a folder or the staging folder cannot be made.
  StagedFolder(const std::filesystem::path& dir, const Keep& keep);
  // Removes the staging folder unless Publish() succeeded: an error leaves DIR untouched.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where `name` is written now (inside the staging folder) and where it will be (in DIR).
  std::filesystem::path StagingPath(const std::string& name) const;
  std::filesystem::path FinalPath(const std::string& name) const;

  // Writes `content` to `name`, checking every step (open, write, flush, fsync, close); throws
  // Error naming the final path and the system's reason (e.g. "No space left on device").
  void WriteFile(const std::string& name, std::string_view content);

  // Makes `name` on its own thread: `job` writes StagingPath(name) itself (the overlay video,
  // whose encoder writes the file), while the caller goes on writing the other files on this
  // one. Returns at once. What `job` reads must outlive this folder (its destructor waits).
  void WriteInBackground(const std::string& name, std::function<void()> job);
  // Waits for `name`'s background write and rethrows its error; returns its wall time in
  // seconds (again on later calls), or 0 when `name` was not written in the background.
  double Await(const std::string& name);

  // Awaits every background write (rethrowing the first error, in name order), then fsyncs
  // the staging folder and swaps it into DIR's place; the previous DIR's content is then
  // removed. Throws Error when the rename fails (DIR is then unchanged).
  void Publish();

  // The folder as the user named it, and the staging folder's path.
  const std::filesystem::path& Dir() const { return dir_; }
  const std::filesystem::path& StagingDir() const { return staging_; }

  // The staging folder name prefix for DIR (`<DIR name>.gaitkit-staging-`).
  static std::string StagingPrefix(const std::filesystem::path& dir);

 private:
  std::filesystem::path dir_;       // as given (messages)
  std::filesystem::path resolved_;  // absolute, symlinks resolved: what is renamed
  std::filesystem::path staging_;
  bool published_ = false;
  std::map<std::string, std::future<double>> background_;  // running or not yet awaited
  std::map<std::string, double> background_seconds_;       // awaited
};

}  // namespace gaitkit
