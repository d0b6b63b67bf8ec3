// Writing a folder of outputs so that it is complete or absent (a reproduction's report, a
// sweep's seed folders): every file goes into a hidden staging folder beside the target,
// ".NAME.scaffold-tmp-XXXXXX", and the staging folder takes the target's place in one rename once
// everything is written. A run killed at any moment leaves the target as it was (absent, or
// the previous complete output), never a mix of two runs.
//
//   core::StagedFolder out("out/reproduce", {"results.json", "report.md"});
//   core::writeFileAtomic(out.file("results.json"), text);  // ... every output
//   out.commit();
//
// Replacing: an existing target folder is replaced whole (atomically, renameat2 with
// RENAME_EXCHANGE where the file system has it, else two renames with a moment in which the
// target is absent). So that replacing cannot delete anything a person put there, it must
// hold nothing but what the new output writes or the `replaceable` names list (checked when
// the StagedFolder is made, so a long run is refused before it starts, and again at commit).
// A symbolic link to a folder is followed (the link stays); a target that is a file, FIFO or
// device is refused. Staging folders of runs that were killed are removed by the next
// StagedFolder for the same target (each live one holds its folder locked, as AtomicFile does).
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace scaffold::core {

// WriteError when one of `inputs` (files the command reads) lies inside `folder`, by any path
// (links followed, "." and ".." resolved): the folder is replaced whole, which would delete the
// input, or write an output over it under its name.
void refuseInputsInside(const std::string& folder, const std::vector<std::string>& inputs);

class StagedFolder {
 public:
  // Creates the target's parent folders if needed. Throws WriteError.
  explicit StagedFolder(const std::string& target, std::vector<std::string> replaceable = {});
  ~StagedFolder();  // removes the staging folder unless committed, or a commit failed (it names it)
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::string& target() const { return target_; }  // after following links
  const std::string& path() const { return staging_; }   // where to write now
  std::string file(const std::string& name) const;       // path() / name
  // Runs `write`, which writes into path(). A WriteError that names a file there is thrown
  // again naming it in `shown` (default: the target), where the person looks for it: the
  // hidden staging folder is removed on the way out.
  void writeInto(const std::function<void()>& write, const std::string& shown = {}) const;
  // Flushes the staged folder to disk and puts it in the target's place.
  void commit();

 private:
  void checkReplaceable(const std::vector<std::string>& also) const;
  std::string keptNote() const;
  std::string path_, target_, staging_;
  std::vector<std::string> replaceable_;
  int fd_ = -1;  // the staging folder, locked
  bool committed_ = false, keep_ = false;
};

}  // namespace scaffold::core
