// Catmull-Clark cages from OBJ files (asset/obj_import.hpp): what a cage becomes, the forms of the
// format it reads, and broken files, each refused by `shadowfit render` with exit code 1 and one
// line naming the file and the problem.
#include "asset/asset_error.hpp"
#include "asset/obj_import.hpp"
#include "subdiv/quad_cage.hpp"
#include "test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace shadowfit {
namespace {

const char* kCubeVertices =
    "v -1 -1 -1\nv 1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\n";
const char* kCubeFaces = "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

std::string cube() { return std::string(kCubeVertices) + kCubeFaces; }

std::string importError(const std::string& text) {
  try {
    importObjCage(text, {});
  } catch (const AssetError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ObjCage, ACubeBecomesOneStandingSmoothCharacterAtItsPlacement) {
  ObjImportOptions options;
  options.placement = glm::translate(glm::mat4(1.0f), {0.0f, 2.0f, 0.0f});
  options.label = "cube";
  const ObjImportResult r = importObjCage(cube(), options);
  const Character& c = r.cage;
  EXPECT_EQ(c.name, "cube");
  ASSERT_TRUE(c.smooth());
  EXPECT_EQ(c.cageQuads.size(), 6u);
  EXPECT_EQ(c.mesh.vertices.size(), 8u);
  EXPECT_EQ(c.mesh.triangleCount(), 12u);  // the flat cage
  EXPECT_EQ(c.cageQuads[0], (std::array<std::uint32_t, 4>{0, 2, 3, 1}));
  ASSERT_EQ(c.jointCount(), 1u);
  for (double t : {0.0, 3.5}) EXPECT_EQ(c.skinMatrices(t).at(0), options.placement);
  // The flat cage's normals point out of the cube.
  for (const SkinnedVertex& v : c.mesh.vertices) EXPECT_GT(glm::dot(v.normal, v.position), 0.0f);
  EXPECT_TRUE(r.notes.empty());
}

// Face corners as v/vt/vn, v//vn and negative (relative) indices; texture coordinates, normals and
// groups read past; materials and tinyobjloader's extensions left out with a note naming the line.
TEST(ObjCage, ReadsTheFormsOfFaceCornersAndLeavesOutWhatACageHasNot) {
  const std::string text = std::string("o box\r\nmtllib box.mtl\n") + kCubeVertices +
                           "vt 0 0\nvt 1 0\nvn 0 0 1\ng sides\nusemtl stone\ns 1\n"
                           "f 1/1/1 3/2/1 4/1/1 2/2/1\nf 5//1 6//1 8//1 7//1\nf -8 -7 -3 -4\n"
                           "f 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\nvw 1 1e38 1\nt crease 2/1/0 1 2 1.5\n";
  const ObjImportResult r = importObjCage(text, {});
  const ObjImportResult plain = importObjCage(cube(), {});
  EXPECT_EQ(r.cage.cageQuads, plain.cage.cageQuads);
  for (const char* note : {"1 'vw' line(s) left out, the first on line 23", "1 't' line(s) left out, the first on line 24",
                           "1 'mtllib' line(s) left out, the first on line 2", "1 'usemtl' line(s) left out, the first on line 15"})
    EXPECT_TRUE(std::any_of(r.notes.begin(), r.notes.end(), [&](const std::string& n) { return n.find(note) != std::string::npos; }))
        << note;
  // Nothing of tinyobjloader's own wording ("material [ 'stone' ] not found in .mtl") is left.
  for (const std::string& n : r.notes) EXPECT_NE(n.find("line(s) left out"), std::string::npos) << n;
}

TEST(ObjCage, CagesThePatchesCannotServeAreRefusedNamingWhy) {
  const std::string vertices = kCubeVertices;
  EXPECT_NE(importError(vertices + "f 1 3 4\n").find("line 9: a face of 3 corners: a Catmull-Clark cage here is quads only"),
            std::string::npos);
  EXPECT_NE(importError(vertices + "f 1 3 4 2\nf 1 2\n").find("line 10: a face of 2 corners"), std::string::npos);
  EXPECT_NE(importError(vertices + "v 5 5 5\nv 5 6 5\nv 6 5 5\nf 1 3 4 2\nf 1 9 10 11\n").find("vertex 1's faces form more than one fan"),
            std::string::npos);
  EXPECT_NE(importError(vertices + "f 1 3 4 9\n").find("face 1 names a vertex the file does not have (8 vertices)"),
            std::string::npos);
  EXPECT_NE(importError(cube() + "v 5 5 5\n").find("vertex 9 is in no face"), std::string::npos);
  EXPECT_NE(importError(vertices + "f 2 4 3 1\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n")
                .find("runs the same way in two faces"),
            std::string::npos);
  // Overflowing and absurdly far coordinates (tinyobjloader reads "nan" and "inf" as 0).
  for (const char* far : {"v 1e400 0 0\n", "v 1e20 0 0\n"})
    EXPECT_NE(importError(far + cube()).find("vertex 1 is not a finite position within 1e15"), std::string::npos) << far;
  EXPECT_NE(importError(vertices).find("no faces"), std::string::npos);
  EXPECT_NE(importError("").find("no faces"), std::string::npos);
}

// A disc of n quads around one vertex: valence n at its centre.
std::string fan(int n) {
  std::string text = "v 0 0 0\n";
  for (int k = 0; k < 2 * n; ++k) {
    const double a = 3.14159265358979 * k / n, r = k % 2 ? 1.2 : 1.0;
    text += "v " + std::to_string(r * std::cos(a)) + " 0 " + std::to_string(-r * std::sin(a)) + "\n";
  }
  for (int i = 0; i < n; ++i)
    text += "f 1 " + std::to_string(2 + 2 * i) + " " + std::to_string(3 + 2 * i) + " " + std::to_string(2 + (2 * i + 2) % (2 * n)) + "\n";
  return text;
}

// The work around a vertex grows as its valence squared: past kMaxCageValence it is refused.
TEST(ObjCage, AVertexInTooManyFacesIsRefusedBeforeThePatchesAreBuilt) {
  using subdiv::kMaxCageValence;
  EXPECT_EQ(importObjCage(fan(kMaxCageValence), {}).cage.cageQuads.size(), static_cast<std::size_t>(kMaxCageValence));
  EXPECT_NE(importError(fan(kMaxCageValence + 1)).find("vertex 1 is in 65 faces, over the limit of 64"), std::string::npos)
      << importError(fan(kMaxCageValence + 1));
  EXPECT_NE(importError(fan(3000)).find("vertex 1 is in 3000 faces"), std::string::npos);
}

TEST(ObjCage, BrokenFilesAreRefusedWithOneLineNamingFileAndProblem) {
  const std::string folder = test::makeTempFolder("obj-bad");
  const std::pair<std::string, std::string> cases[] = {
      {"triangles.obj", std::string(kCubeVertices) + "f 1 2 3\n"},
      {"stray-vertices.obj", std::string(kCubeVertices) + "f 1 3 4 2\n"},
      {"binary.obj", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)},
  };
  for (const auto& [name, text] : cases) {
    const std::string path = folder + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    const test::CommandResult r =
        test::runShadowfit({"render", "--scene", path, "--size", "32x32", "--technique", "basic@64", "--out", folder + "/out"});
    EXPECT_EQ(r.exitCode, 1) << name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(path + ": "), std::string::npos) << r.err;
  }
}

// A cage alone and in a scene file, rendered with its patches and compared against Embree's
// limit surface.
TEST(ObjCage, RendersAloneAndFromASceneFile) {
  const std::string folder = test::makeTempFolder("obj-scene");
  std::ofstream(folder + "/cube.obj") << cube();
  std::ofstream(folder + "/scene.json") << R"({"models": [{"file": "cube.obj", "translation": [0, 1.5, 0]},
                                                    {"file": "cube.obj", "translation": [4, 1.5, 0], "scale": 0.5}]})";
  for (const std::string scene : {"cube.obj", "scene.json"}) {
    const test::CommandResult r = test::runShadowfit({"compare", "--scene", folder + "/" + scene, "--size", "64x36", "--frames", "1",
                                                      "--techniques", "fit-shadowed@256", "--out", folder + "/out-" + scene});
    EXPECT_EQ(r.exitCode, 0) << scene << ": " << r.err;
  }
}

// A cage far from the origin is stored about its own centre, the offset in its placement, so the
// scene re-bases it like any model: at x = 1e5 it measures as at the origin (it measured 9.9%
// against 0.34% when its vertices kept the offset).
TEST(ObjCage, AFarCageMeasuresAsItDoesAtTheOrigin) {
  const std::string folder = test::makeTempFolder("obj-far");
  std::string far;
  for (const char* line : {"v 99999 -1 -1\n", "v 100001 -1 -1\n", "v 99999 1 -1\n", "v 100001 1 -1\n", "v 99999 -1 1\n",
                           "v 100001 -1 1\n", "v 99999 1 1\n", "v 100001 1 1\n"})
    far += line;
  std::ofstream(folder + "/near.obj") << cube();
  std::ofstream(folder + "/far.obj") << far + kCubeFaces;
  const ObjImportResult farCage = importObjCage(far + kCubeFaces, {});
  for (const SkinnedVertex& v : farCage.cage.mesh.vertices) EXPECT_LE(glm::length(v.position), 2.0f);
  EXPECT_EQ(glm::vec3(farCage.cage.skinMatrices(0.0).at(0)[3]), glm::vec3(100000.0f, 0.0f, 0.0f));
  auto measure = [&](const std::string& scene) {
    const std::string out = folder + "/out-" + scene;
    const test::CommandResult r = test::runShadowfit({"compare", "--scene", folder + "/" + scene, "--size", "128x72",
                                                      "--techniques", "basic@1024", "--out", out});
    EXPECT_EQ(r.exitCode, 0) << scene << ": " << r.err;
    std::ifstream in(out + "/metrics.json");
    return nlohmann::json::parse(in)["techniques"][0];
  };
  const nlohmann::json near = measure("near.obj"), farRun = measure("far.obj");
  EXPECT_GT(near.at("receivers").get<long>(), 1000);
  EXPECT_NEAR(farRun.at("receivers").get<double>(), near.at("receivers").get<double>(), 0.01 * near.at("receivers").get<double>());
  EXPECT_NEAR(farRun.at("mismatch").get<double>(), near.at("mismatch").get<double>(), 0.1 * near.at("mismatch").get<double>() + 1e-4);
}

}  // namespace
}  // namespace shadowfit
