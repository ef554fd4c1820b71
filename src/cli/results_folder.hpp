// Where compare's results go (--out): a run writes into a fresh staging folder inside --out and
// its results are moved into place only once they are all written. A run that fails (a full disk,
// a bad scene, a crash, a kill) leaves the earlier run's results whole; one interrupted between
// frames writes and moves in what it measured (marked partial), so --out holds one run, never two
// mixed. Nothing inside --out is followed: a link where compare writes a file or a folder is
// removed and replaced (its target left alone), and compare's own names are the only ones moved.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace shadowfit::cli {

// What an earlier compare run left in a folder, by the names compare writes: its files (metrics.json,
// report.html, strip.png, truth_visibility.png, suite.json) and its folders (each technique's images,
// each suite view's run, named from the earlier metrics.json's technique entries or the suite's
// fixed views). Paths a file holds are never used.
struct EarlierRun {
  std::vector<std::string> files;
  std::vector<std::pair<std::string, EarlierRun>> folders;
};

// Throws CommandError when `folder` (or a suite view in it) holds a metrics.json that compare did
// not write: refused before anything is written or moved.
EarlierRun findEarlierRun(const std::string& folder);

class StagedResults {
 public:
  // `out` must exist and be writable (requireWritableFolder); makes the hidden staging folder in it.
  explicit StagedResults(const std::string& out);
  // Not committed: the staging folder and all it holds are removed, --out left as it was.
  // Committed: the earlier run's entries are removed.
  ~StagedResults();
  StagedResults(const StagedResults&) = delete;
  StagedResults& operator=(const StagedResults&) = delete;

  // Where the run writes.
  const std::string& folder() const { return folder_; }
  // Whether the run wrote anything there.
  bool written() const;
  // Moves the earlier run's entries out of --out (a real folder keeps what is not compare's: it
  // goes only once empty), then every staged entry in, replacing a file or link of its name and
  // merging into a real folder of its name; SIGINT, SIGTERM and SIGHUP wait until it is done.
  // A failed move (rare: a rename in one folder) throws IoError naming where the earlier run's
  // and the new run's entries are, both kept.
  void commit(const EarlierRun& earlier);
  // Whether commit() has begun moving entries.
  bool committing() const { return started_; }

 private:
  std::string out_, folder_, trash_;
  bool started_ = false, done_ = false;
};

}  // namespace shadowfit::cli
