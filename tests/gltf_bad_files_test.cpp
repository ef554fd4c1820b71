// Broken and hostile glTF files: each one is refused by `shadowfit render` with exit code 1 and
// one line on stderr that names the file and the problem; never a crash, hang or huge allocation.
#include "asset/gltf_document.hpp"
#include "gltf/gltf_builder.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <algorithm>
#include <cstring>
#include <functional>

namespace shadowfit {
namespace {

using test::GltfBuilder;
using nlohmann::json;

struct BadFile {
  std::string name;    // file name, its extension picks the format
  std::string expect;  // a phrase the error line must contain
  std::function<std::vector<std::uint8_t>(const std::string& folder)> make;
};

std::vector<std::uint8_t> bytesOf(const std::string& text) { return {text.begin(), text.end()}; }

// The skinned strip with its JSON changed by `edit`, as .glb.
std::function<std::vector<std::uint8_t>(const std::string&)> stripWith(std::function<void(GltfBuilder&)> edit) {
  return [edit](const std::string&) {
    GltfBuilder b = test::skinnedStrip();
    edit(b);
    return b.glb();
  };
}

// A PNG that is only a header claiming width x height (no pixel data); stb_image itself refuses
// images over 2^30 bytes, so the loader's own limit (8192^2 pixels) is what 9000^2 meets.
std::vector<std::uint8_t> pngHeader(std::uint32_t width, std::uint32_t height) {
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (std::uint32_t v : {width, height})
    for (int s = 24; s >= 0; s -= 8) png.push_back(static_cast<std::uint8_t>(v >> s));
  png.insert(png.end(), {8, 6, 0, 0, 0, 0, 0, 0, 0});  // 8-bit RGBA, then a (wrong) CRC
  return png;
}

// The container and its buffers: what the loader reads before any node.
std::vector<BadFile> badContainerFiles() {
  return {
      {"truncated.glb", "truncated GLB", [](const std::string&) {
         std::vector<std::uint8_t> glb = test::skinnedStrip().glb();
         glb.resize(glb.size() / 2);
         return glb;
       }},
      {"short-length.glb", "less than a header", [](const std::string&) {  // found by the fuzzer
         std::vector<std::uint8_t> glb = test::skinnedStrip().glb();
         glb[8] = 11, glb[9] = glb[10] = glb[11] = 0;  // total length 11, JSON chunk still long
         return glb;
       }},
      {"magic.glb", "bad magic", [](const std::string&) {
         std::vector<std::uint8_t> glb = test::skinnedStrip().glb();
         glb[3] = 'X';
         return glb;
       }},
      {"notjson.glb", "not valid JSON", [](const std::string&) {
         std::vector<std::uint8_t> glb = test::skinnedStrip().glb();
         std::uint32_t jsonBytes = 0;
         std::memcpy(&jsonBytes, glb.data() + 12, 4);
         std::fill_n(glb.begin() + 20, jsonBytes, static_cast<std::uint8_t>('#'));
         return glb;
       }},
      {"accessor-past-view.glb", "past the end of buffer view",
       stripWith([](GltfBuilder& b) { b.json["accessors"][0]["count"] = 1000; })},
      {"view-past-buffer.glb", "past buffer 0", stripWith([](GltfBuilder& b) {
         b.json["bufferViews"][0]["byteLength"] = b.bin.size() + 64;
       })},
      {"index-past-vertices.glb", "past the vertex count", stripWith([](GltfBuilder& b) {
         const int bad = b.addIntegers(std::vector<std::uint16_t>{0, 1, 99}, "SCALAR");
         b.json["meshes"][0]["primitives"][0]["indices"] = bad;
       })},
      {"joint-past-skin.glb", "past the skin's 2 joints", stripWith([](GltfBuilder& b) {
         std::vector<std::uint8_t> joints(18 * 4, 0);
         joints[4 * 7] = 5;
         b.json["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = b.addIntegers(joints, "VEC4");
       })},
      {"nan-position.glb", "not finite", stripWith([](GltfBuilder& b) {
         std::vector<float> p(18 * 3, 0.0f);
         p[4] = std::nanf("");
         b.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = b.addFloats(p, "VEC3");
       })},
      {"huge-position.glb", "beyond", stripWith([](GltfBuilder& b) {
         std::vector<float> p(18 * 3, 0.0f);
         p[9] = 1e9f;
         b.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = b.addFloats(p, "VEC3");
       })},
      {"absurd-count.glb", "over the limit", stripWith([](GltfBuilder& b) { b.json["accessors"][0]["count"] = 1000000000; })},
      {"absurd-buffer.gltf", "over the limit", [](const std::string&) {
         json doc = test::skinnedStrip().json;
         doc["buffers"] = {{{"byteLength", 1000000000000LL}, {"uri", "big.bin"}}};
         return bytesOf(doc.dump());
       }},
  };
}

// The scene inside: nodes, animations, buffers and images it names.
std::vector<BadFile> badSceneFiles() {
  return {
      {"cycle.glb", "cycle", stripWith([](GltfBuilder& b) { b.json["nodes"][1]["children"] = {0}; })},
      // Finite but past what a float pipeline can use: a far translation is re-based, these are not.
      {"huge-scale.glb", "node 1: scale is beyond +-1e6",
       stripWith([](GltfBuilder& b) { b.json["nodes"][1]["scale"] = {1e30, 1.0, 1.0}; })},
      {"far-keys.glb", "translation keys are beyond +-1e9", stripWith([](GltfBuilder& b) {
         const int times = b.addFloats({0.0f, 1.0f}, "SCALAR"), values = b.addFloats({0, 0, 0, 1e30f, 0, 0}, "VEC3");
         b.json["animations"][0] = {{"name", "far"},
                                    {"samplers", {{{"input", times}, {"output", values}}}},
                                    {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}};
       })},
      {"late-keys.glb", "a key time is beyond 1e6 s", stripWith([](GltfBuilder& b) {
         const int times = b.addFloats({0.0f, 1e30f}, "SCALAR"), values = b.addFloats({0, 0, 0, 1, 0, 0}, "VEC3");
         b.json["animations"][0] = {{"name", "late"},
                                    {"samplers", {{{"input", times}, {"output", values}}}},
                                    {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}};
       })},
      {"deep.glb", "nested deeper", [](const std::string&) {
         // Made as text: a nlohmann::json this deep would overflow the test's own stack on copy.
         const GltfBuilder b = test::skinnedStrip();
         json doc = b.json;
         doc["buffers"] = {{{"byteLength", b.bin.size()}}};
         std::string text = doc.dump();
         text.pop_back();  // the closing brace
         text += ",\"extras\":" + std::string(5000, '[') + std::string(5000, ']') + "}";
         return packGlb(text, b.bin);
       }},
      {"bad-base64.gltf", "not valid base64", [](const std::string&) {
         json doc = {{"asset", {{"version", "2.0"}}}};
         doc["buffers"] = {{{"byteLength", 8}, {"uri", "data:application/octet-stream;base64,AAAA*AAA"}}};
         return bytesOf(doc.dump());
       }},
      {"short-data-uri.gltf", "byteLength says", [](const std::string&) {
         json doc = {{"asset", {{"version", "2.0"}}}};
         doc["buffers"] = {{{"byteLength", 1000}, {"uri", "data:application/octet-stream;base64,AAAAAAAA"}}};
         return bytesOf(doc.dump());
       }},
      {"missing-buffer.gltf", "missing.bin", [](const std::string&) {
         json doc = test::skinnedStrip().json;
         doc["buffers"] = {{{"byteLength", test::skinnedStrip().bin.size()}, {"uri", "missing.bin"}}};
         return bytesOf(doc.dump());
       }},
      {"missing-image.gltf", "could not be loaded", [](const std::string& folder) {
         GltfBuilder b = test::texturedQuad();
         b.json["images"][0] = {{"uri", "missing.png"}};
         b.writeGltf(folder + "/missing-image.gltf", "missing-image.bin");  // with its .bin
         const std::vector<char> text = test::readFileBytes(folder + "/missing-image.gltf");
         return std::vector<std::uint8_t>(text.begin(), text.end());
       }},
      {"huge-image.glb", "over the limit of 67108864 pixels an image", [](const std::string&) {
         GltfBuilder b = test::texturedQuad();
         const std::vector<std::uint8_t> png = pngHeader(9000, 9000);
         b.json["images"][0] = {{"bufferView", b.addView(png.data(), png.size())}, {"mimeType", "image/png"}};
         return b.glb();
       }},
      {"required-extension.glb", "KHR_draco_mesh_compression", stripWith([](GltfBuilder& b) {
         b.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
       })},
      {"empty.gltf", "empty file", [](const std::string&) { return std::vector<std::uint8_t>{}; }},
  };
}

std::vector<BadFile> badFiles() {
  std::vector<BadFile> files = badContainerFiles();
  for (BadFile& f : badSceneFiles()) files.push_back(std::move(f));
  return files;
}

void PrintTo(const BadFile& bad, std::ostream* os) { *os << bad.name; }

class GltfBadFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(GltfBadFile, IsRefusedWithOneLineNamingFileAndProblem) {
  const BadFile& bad = GetParam();
  const std::string folder = test::makeTempFolder("gltf-bad");
  const std::string path = folder + "/" + bad.name;
  test::writeBytes(path, bad.make(folder));
  const test::CommandResult r = test::runShadowfit(
      {"render", "--scene", path, "--size", "32x32", "--technique", "basic@64", "--out", folder + "/out"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad.expect), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Cases, GltfBadFile, ::testing::ValuesIn(badFiles()), [](const ::testing::TestParamInfo<BadFile>& param) {
  std::string name = param.param.name;
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
});

// Paths stay inside the asset's folder unless --allow-outside-paths: a buffer uri climbing out,
// an absolute one, a scene file's model in the folder above.
TEST(GltfPaths, OutsideTheAssetsFolderAreRefusedUnlessAllowed) {
  const std::string root = test::makeTempFolder("gltf-paths");
  const std::string folder = root + "/asset";
  std::filesystem::create_directories(folder);
  const GltfBuilder strip = test::skinnedStrip();
  strip.writeGltf(root + "/above.gltf", "above.bin");  // above.bin sits in root, outside `folder`
  auto render = [&](const std::string& scene, bool allow) {
    std::vector<std::string> args = {"render", "--scene", scene, "--size", "32x32", "--technique", "basic@64", "--out", root + "/out"};
    if (allow) args.push_back("--allow-outside-paths");
    return test::runShadowfit(args);
  };
  const std::vector<char> aboveText = test::readFileBytes(root + "/above.gltf");
  const json written = json::parse(aboveText.begin(), aboveText.end());  // with the buffer's byteLength
  json climbing = written;
  climbing["buffers"][0]["uri"] = "../above.bin";
  test::writeBytes(folder + "/climbing.gltf", bytesOf(climbing.dump()));
  const test::CommandResult refused = render(folder + "/climbing.gltf", false);
  EXPECT_EQ(refused.exitCode, 1) << refused.err;
  EXPECT_NE(refused.err.find("buffers[0].uri '../above.bin' climbs out of the asset's folder"), std::string::npos) << refused.err;
  EXPECT_EQ(render(folder + "/climbing.gltf", true).exitCode, 0);
  // Percent-encoded dots are the same climb.
  climbing["buffers"][0]["uri"] = "%2E%2E/above.bin";
  test::writeBytes(folder + "/encoded.gltf", bytesOf(climbing.dump()));
  EXPECT_NE(render(folder + "/encoded.gltf", false).err.find("climbs out"), std::string::npos);
  json absolute = written;
  absolute["buffers"][0]["uri"] = root + "/above.bin";
  test::writeBytes(folder + "/absolute.gltf", bytesOf(absolute.dump()));
  const test::CommandResult absoluteRefused = render(folder + "/absolute.gltf", false);
  EXPECT_EQ(absoluteRefused.exitCode, 1);
  EXPECT_NE(absoluteRefused.err.find("is absolute"), std::string::npos) << absoluteRefused.err;
  EXPECT_EQ(render(folder + "/absolute.gltf", true).exitCode, 0);
  // A scene file naming a model in the folder above.
  test::writeBytes(root + "/model.glb", strip.glb());
  std::ofstream(folder + "/scene.json") << R"({"models": [{"file": "../model.glb"}]})";
  const test::CommandResult scene = render(folder + "/scene.json", false);
  EXPECT_EQ(scene.exitCode, 1);
  EXPECT_NE(scene.err.find("models[0].file '../model.glb' climbs out"), std::string::npos) << scene.err;
  EXPECT_EQ(render(folder + "/scene.json", true).exitCode, 0);
}

// A damaged image that no material the testbed reads uses (an emissive map): a warning, and the
// model loads; the same image as the base colour still refuses the file.
TEST(GltfBadImage, UnusedDamagedImageWarnsAndTheModelLoads) {
  const std::string folder = test::makeTempFolder("gltf-unused-image");
  GltfBuilder b = test::texturedQuad();
  const std::vector<std::uint8_t> junk = {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
  b.json["images"].push_back({{"bufferView", b.addView(junk.data(), junk.size())}, {"mimeType", "image/png"}});
  b.json["textures"].push_back({{"source", 1}});
  b.json["materials"][0]["emissiveTexture"] = {{"index", 1}};
  const std::string path = folder + "/emissive.glb";
  test::writeBytes(path, b.glb());
  const test::CommandResult r = test::runShadowfit(
      {"render", "--scene", path, "--size", "32x32", "--technique", "basic@64", "--out", folder + "/out"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("image 1 not an image stb_image can read"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ignored unless a material uses it"), std::string::npos) << r.err;

  b.json["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 1}};
  test::writeBytes(path, b.glb());
  const test::CommandResult used = test::runShadowfit(
      {"render", "--scene", path, "--size", "32x32", "--technique", "basic@64", "--out", folder + "/out"});
  EXPECT_EQ(used.exitCode, 1) << used.err;
  EXPECT_NE(used.err.find("image 1 could not be loaded (not an image stb_image can read"), std::string::npos) << used.err;
}

}  // namespace
}  // namespace shadowfit
