// `shadowfit export`: a scene (built-in or loaded) written as a .glb, its animation sampled into
// keys: the built-in walker becomes a skinned, animated glTF asset.
#include "cli/cli_common.hpp"
#include "cli/commands.hpp"

#include "asset/asset_error.hpp"
#include "asset/gltf_export.hpp"

#include <cstdio>
#include <memory>

namespace shadowfit::cli {

CommandRunner addExportCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand("export", "Write a scene as glTF 2.0 binary (.glb) with its animation sampled");
  struct Options {
    SceneOptions scene;
    std::string out = "out/scene.glb";
    GltfExportOptions gltf;
  };
  auto o = std::make_shared<Options>();
  command->add_option("--scene", o->scene.scene, "Scene to write (built-in name or scene file)")->capture_default_str();
  command->add_option("--copies", o->scene.copies, "Copies of the default scene's architecture")
      ->check(integerRange(1, 64))
      ->capture_default_str();
  command->add_option("--lights", o->scene.lamps, "Lamps of the default scene (0..64), written as KHR_lights_punctual lights")
      ->check(integerRange(0, kMaxDefaultSceneLamps));
  command->add_option("--seconds", o->gltf.seconds, "Seconds of animation to sample")
      ->check(finiteRange(0.0, 3600.0))
      ->capture_default_str();
  command->add_option("--fps", o->gltf.fps, "Animation keys per second")->check(finiteRange(1.0, 240.0))->capture_default_str();
  command->add_option("--out", o->out, "Output .glb file")->check(nonEmptyPath())->capture_default_str();
  command
      ->add_option_function<std::string>(
          "--what", [o](const std::string& v) { o->gltf.charactersOnly = v == "characters"; },
          "all (default) or characters (the animated figures alone)")
      ->check(CLI::IsMember({"all", "characters"}));
  return [o]() {
    const Scene scene = o->scene.makeScene();
    // Our loader refuses a .glb with no meshes: do not write one.
    if (o->gltf.charactersOnly && scene.characters.empty())
      throw CommandError("scene '" + scene.name + "' has no characters to export (--what characters)");
    try {
      exportGltf(scene, o->out, o->gltf);
    } catch (const AssetError& e) {
      throw CommandError(e.what());
    }
    std::size_t triangles = 0;
    for (const Character& c : scene.characters) triangles += c.mesh.triangleCount();
    if (!o->gltf.charactersOnly) triangles = scene.triangleCount();
    std::printf("wrote %s: %zu triangles, %zu characters, %.1f s of animation at %.0f keys/s\n", o->out.c_str(),
                triangles, scene.characters.size(), o->gltf.seconds, o->gltf.fps);
    return kExitOk;
  };
}

}  // namespace shadowfit::cli
