#include "test_support.hpp"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <vector>

namespace shadowfit::test {

HeadlessContext& glContext() {
  static HeadlessContext context;
  return context;
}

TracedRenderer::TracedRenderer(const Scene& scene, const RenderSettings& settings)
    : context_(glContext()), scene_(scene), renderer_(scene, settings), metrics_(renderer_), rays_(scene) {}

TracedFrame TracedRenderer::frame(double t) {
  renderer_.render(t);
  TracedFrame f;
  f.samples = metrics_.run();
  rays_.update(renderer_.frame());
  f.truth = rays_.traceShadows(f.samples, scene_.light(renderer_.settings().fit.light));
  return f;
}

ShadowMetrics TracedRenderer::measure(const std::vector<double>& times) {
  std::vector<ShadowMetrics> frames;
  for (double t : times) {
    const TracedFrame f = frame(t);
    frames.push_back(measureShadows(f.samples, f.truth));
  }
  return averageOverFrames(frames);
}

double srgbToLinear(std::uint8_t value) {
  const double c = value / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

namespace {

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

namespace {

// The folders this process made, removed when it exits if every test passed (a failure keeps them
// for a look, and says where); SHADOWFIT_KEEP_TEST_FILES=1 keeps them always.
class TempFolders {
 public:
  void add(const std::filesystem::path& folder) {
    std::lock_guard<std::mutex> lock(mutex_);
    folders_.push_back(folder);
  }
  ~TempFolders() {
    const char* keep = std::getenv("SHADOWFIT_KEEP_TEST_FILES");
    const bool passed = ::testing::UnitTest::GetInstance()->Passed();
    for (const std::filesystem::path& folder : folders_) {
      if (passed && !(keep != nullptr && std::string(keep) == "1")) {
        std::error_code ignored;
        std::filesystem::remove_all(folder, ignored);
      } else {
        std::fprintf(stderr, "kept %s\n", folder.c_str());
      }
    }
  }

 private:
  std::mutex mutex_;
  std::vector<std::filesystem::path> folders_;
};

TempFolders& tempFolders() {
  static TempFolders folders;
  return folders;
}

}  // namespace

std::string makeTempFolder(const std::string& stem) {
  static std::atomic<int> counter{0};
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("shadowfit-test-" + stem + "-" + std::to_string(getpid()) + "-" +
                                        std::to_string(counter++));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  tempFolders().add(folder);
  return folder.string();
}

CommandResult runShadowfit(const std::vector<std::string>& arguments, const std::vector<std::string>& prefix) {
  const std::string folder = makeTempFolder("cmd");
  std::string command;
  for (const std::string& p : prefix) command.append(shellQuote(p)).append(" ");
  command.append(shellQuote(SHADOWFIT_EXECUTABLE));
  // Appended piece by piece: GCC 12 warns (wrongly, -Wrestrict) on `" " + std::string`.
  for (const std::string& a : arguments) command.append(" ").append(shellQuote(a));
  command.append(" >").append(shellQuote(folder + "/out"));
  command.append(" 2>").append(shellQuote(folder + "/err"));
  command.append(" </dev/null");
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = readText(folder + "/out");
  result.err = readText(folder + "/err");
  std::filesystem::remove_all(folder);
  return result;
}

int runShadowfitInterrupted(const std::vector<std::string>& arguments, int seconds) {
  std::string command = shellQuote(SHADOWFIT_EXECUTABLE);
  for (const std::string& a : arguments) command.append(" ").append(shellQuote(a));
  command.append(" >/dev/null 2>&1 & pid=$!; sleep ").append(std::to_string(seconds)).append("; kill -INT $pid; wait $pid; exit $?");
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

RgbImage readRgb(const std::string& path) {
  RgbImage image;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
  if (!data) return RgbImage{};
  image.pixels.assign(data, data + static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
  stbi_image_free(data);
  return image;
}

std::vector<char> readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

RenderSettings smallFrame(FitTechnique technique, int width, int height, int shadowResolution) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.fit.shadowResolution = shadowResolution;
  s.fit.technique = technique;
  return s;
}

std::vector<glm::vec4> readRgba32f(GLuint texture, int width, int height) {
  std::vector<glm::vec4> data(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(data.size() * sizeof(glm::vec4)), data.data());
  return data;
}

}  // namespace shadowfit::test
