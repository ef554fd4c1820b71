#include "cli/results_folder.hpp"

#include "cli/cli_common.hpp"
#include "cli/compare_lamps.hpp"
#include "cli/compare_suite.hpp"
#include "cli/technique_list.hpp"
#include "report/compare_report.hpp"
#include "util/io_error.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <pthread.h>
#include <unistd.h>

namespace shadowfit::cli {
namespace fs = std::filesystem;
namespace {

constexpr const char* kTopFiles[] = {"metrics.json", "report.html", kStripPng, kTruthVisibilityPng, "suite.json", "frame.json"};
constexpr const char* kImageFiles[] = {kFramePng, kCropPng,          kErrorPng,          kTexelsPng,
                                       kLayersPng, kAnimationWebp, kVisibilityErrorPng};

bool present(const fs::path& path) {
  std::error_code error;
  return fs::exists(fs::symlink_status(path, error));
}

// A real folder, not a link to one.
bool realFolder(const fs::path& path) {
  std::error_code error;
  return fs::is_directory(fs::symlink_status(path, error));
}

// The image folders an earlier metrics.json names, each name parsed as one technique entry (so
// "../x" or "/x" names nothing); a file that is not one of ours is refused.
std::vector<std::string> techniqueFolders(const fs::path& folder) {
  std::vector<std::string> names;
  try {
    std::ifstream in(folder / "metrics.json");
    const nlohmann::json earlier = nlohmann::json::parse(in);
    for (const nlohmann::json& t : earlier.at("techniques")) {
      const std::string name = t.at("name").get<std::string>();
      if (!parseLampShadows(name)) parseTechniqueSpec(name);  // one entry of either kind, or thrown
      names.push_back(folderName(name));
    }
  } catch (const std::exception&) {
    throw CommandError("'" + folder.string() + "' holds a metrics.json that compare did not write; choose another --out");
  }
  return names;
}

// A folder the earlier run made: a link there is only itself (moved, never followed).
std::pair<std::string, EarlierRun> imageFolder(const fs::path& out, const std::string& name) {
  EarlierRun images;
  if (realFolder(out / name))
    for (const char* file : kImageFiles)
      if (present(out / name / file)) images.files.emplace_back(file);
  return {name, std::move(images)};
}

// Signals that would end the process wait while a commit moves entries.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t held;
    sigemptyset(&held);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&held, s);
    pthread_sigmask(SIG_BLOCK, &held, &previous_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t previous_;
};

// Makes a fresh folder `stem`XXXXXX in `out`.
std::string makeUniqueFolder(const fs::path& out, const std::string& stem) {
  std::string pattern = (out / (stem + "XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr)
    throw CommandError("cannot make a staging folder in '" + out.string() + "': " + std::strerror(errno));
  return pattern;
}

void renameOrThrow(const fs::path& from, const fs::path& to) {
  std::error_code error;
  fs::rename(from, to, error);
  if (error) throw IoError("cannot move '" + from.string() + "' to '" + to.string() + "': " + error.message());
}

// Moves whatever is at `path` (a file, a link, a folder) into the trash under a fresh name.
void moveAside(const fs::path& path, const fs::path& trash) {
  if (!present(path)) return;
  static int count = 0;
  renameOrThrow(path, trash / std::to_string(count++));
}

void retire(const fs::path& out, const EarlierRun& earlier, const fs::path& trash) {
  for (const std::string& file : earlier.files) moveAside(out / file, trash);
  for (const auto& [name, inside] : earlier.folders) {
    const fs::path folder = out / name;
    if (!realFolder(folder)) {
      moveAside(folder, trash);
      continue;
    }
    retire(folder, inside, trash);
    std::error_code error;
    if (fs::is_empty(folder, error)) fs::remove(folder, error);
  }
}

// Every staged entry into `out`: a folder onto a real folder merges, anything else replaces.
void place(const fs::path& staged, const fs::path& out, const fs::path& trash) {
  for (const fs::directory_entry& entry : fs::directory_iterator(staged)) {
    const fs::path target = out / entry.path().filename();
    if (entry.is_directory() && !entry.is_symlink() && realFolder(target)) {
      place(entry.path(), target, trash);
      continue;
    }
    moveAside(target, trash);
    renameOrThrow(entry.path(), target);
  }
}

// The staging and trash folders a killed run left (its process gone), removed.
void removeStaleStaging(const fs::path& out) {
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(out, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(".shadowfit-new-", 0) != 0 && name.rfind(".shadowfit-old-", 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + 15, nullptr, 10);
    if (pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH && !entry.is_symlink()) fs::remove_all(entry.path(), error);
  }
}

}  // namespace

EarlierRun findEarlierRun(const std::string& folder) {
  const fs::path out(folder);
  EarlierRun run;
  for (const char* file : kTopFiles)
    if (present(out / file)) run.files.emplace_back(file);
  if (fs::is_regular_file(fs::symlink_status(out / "metrics.json")))
    for (const std::string& name : techniqueFolders(out)) run.folders.push_back(imageFolder(out, name));
  if (present(out / "frame.json") && present(out / "lamps"))  // compare with both lists: the lamps' run
    run.folders.emplace_back("lamps", realFolder(out / "lamps") ? findEarlierRun((out / "lamps").string()) : EarlierRun{});
  if (!present(out / "suite.json")) return run;
  for (const SuiteView& view : suiteViews()) {
    const fs::path viewFolder = out / view.name;
    if (present(viewFolder)) run.folders.emplace_back(view.name, realFolder(viewFolder) ? findEarlierRun(viewFolder.string()) : EarlierRun{});
  }
  return run;
}

StagedResults::StagedResults(const std::string& out) : out_(out) {
  removeStaleStaging(out);
  const std::string pid = std::to_string(getpid()) + "-";
  folder_ = makeUniqueFolder(out, ".shadowfit-new-" + pid);
  trash_ = makeUniqueFolder(out, ".shadowfit-old-" + pid);
}

StagedResults::~StagedResults() {
  if (started_ && !done_) return;  // a failed commit: both kept, named by its error
  std::error_code error;
  fs::remove_all(folder_, error);  // remove_all removes links, never what they point to
  fs::remove_all(trash_, error);
}

bool StagedResults::written() const {
  std::error_code error;
  return !fs::is_empty(folder_, error);
}

void StagedResults::commit(const EarlierRun& earlier) {
  const SignalsHeld held;
  started_ = true;
  try {
    retire(out_, earlier, trash_);
    place(folder_, out_, trash_);
  } catch (const IoError& e) {
    throw IoError(std::string(e.what()) + " (the earlier run's entries are in '" + trash_ + "', the new run's in '" + folder_ + "')");
  }
  done_ = true;
}

}  // namespace shadowfit::cli
