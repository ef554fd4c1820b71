// shadowfit_gltf_samples: writes the sample glTF files of gltf_builder.hpp to disk.
//   corpus DIR             the fuzzer's seed corpus (fuzz/corpus is generated with this)
//   grid TRIANGLES FILE    a static grid of about TRIANGLES triangles, for load timing: FILE.glb, or
//                          FILE.gltf with the buffer in a base64 data URI
//   strip FILE / quad FILE the skinned strip and the textured quad (.glb)
#include "gltf/gltf_builder.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

using namespace shadowfit::test;

int main(int argc, char** argv) {
  const std::string usage = "usage: shadowfit_gltf_samples corpus DIR | grid TRIANGLES FILE | strip FILE | quad FILE\n";
  try {
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "corpus" && argc == 3) {
      const std::string dir = argv[2];
      skinnedStrip().writeGlb(dir + "/strip.glb");
      const std::string text = skinnedStrip().gltfWithDataUri();
      writeBytes(dir + "/strip.gltf", std::vector<std::uint8_t>(text.begin(), text.end()));
      texturedQuad().writeGlb(dir + "/quad.glb");
      grid(32).writeGlb(dir + "/grid.glb");
      return 0;
    }
    if (what == "grid" && argc == 4) {
      const GltfBuilder b = grid(std::strtoull(argv[2], nullptr, 10));
      const std::string file = argv[3];
      if (file.size() > 5 && file.substr(file.size() - 5) == ".gltf") {
        const std::string text = b.gltfWithDataUri();
        writeBytes(file, std::vector<std::uint8_t>(text.begin(), text.end()));
      } else {
        b.writeGlb(file);
      }
      return 0;
    }
    if ((what == "strip" || what == "quad") && argc == 3) {
      (what == "strip" ? skinnedStrip() : texturedQuad()).writeGlb(argv[2]);
      return 0;
    }
    std::fputs(usage.c_str(), stderr);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shadowfit_gltf_samples: %s\n", e.what());
    return 1;
  }
}
