// libFuzzer target for the scene JSON loader (--scene FILE.json): any bytes as a scene file in a
// folder that holds one small glTF model (tri.gltf) and a Catmull-Clark cage (cube.obj), through the field checks, the path policy,
// the model loads and the automatic framing, then the scene evaluated. A bad file must end in
// AssetError; anything else is a finding. How to run it: README, "Fuzzing the loader".
#include "asset/asset_error.hpp"
#include "asset/scene_file.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace {

// One triangle, its buffer inline (a data URI): the model every fuzzed scene may name.
constexpr const char* kTriangle =
    R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
    R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
    R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
    R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";

// A cube cage: the OBJ model a fuzzed scene may name.
constexpr const char* kCube =
    "v -1 -1 -1\nv 1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\n"
    "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

std::string folder;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  char pattern[] = "/tmp/shadowfit-fuzz-scene-XXXXXX";
  if (!mkdtemp(pattern)) std::abort();
  folder = pattern;
  std::ofstream(folder + "/tri.gltf") << kTriangle;
  std::ofstream(folder + "/cube.obj") << kCube;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shadowfit;
  const std::string path = folder + "/scene.json";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    // Paths stay inside the folder (the default policy): the fuzzer reads nothing else.
    const LoadedSceneFile loaded = loadSceneFile(path);
    for (double t : {0.0, 0.5, 7.3}) (void)loaded.scene.evaluate(t);
  } catch (const AssetError&) {
  }
  return 0;
}
