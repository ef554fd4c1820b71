// `shadowfit info`: which OpenGL the testbed gets and how; with --scene, what a scene holds and
// how long it took to load (no OpenGL needed).
#include "cli/cli_common.hpp"
#include "cli/commands.hpp"
#include "render/lamp_casters.hpp"
#include "lamps/lamp_layout.hpp"

#include "gl/gl_context.hpp"
#include <shadowfit/version.hpp>

#include <epoxy/gl.h>

#include <chrono>
#include <cstdio>

namespace shadowfit::cli {
namespace {

int printSceneInfo(const SceneOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Scene scene = options.makeScene();
  const double loadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::size_t instances = 0, joints = 0;
  for (const StaticMeshSet& set : scene.staticMeshes) instances += set.worldFromModel.size();
  for (const Character& c : scene.characters) joints += c.jointCount();
  const Aabb bounds = scene.staticBounds();
  std::printf("scene:            %s\n", scene.name.c_str());
  std::printf("triangles:        %zu\n", scene.triangleCount());
  std::printf("static meshes:    %zu (%zu instances)\n", scene.staticMeshes.size(), instances);
  std::printf("characters:       %zu (%zu joints)\n", scene.characters.size(), joints);
  std::printf("materials:        %zu (%zu textures)\n", scene.materials.size(), scene.textures.size());
  std::size_t byType[3] = {0, 0, 0};  // sun (directional), spot, point
  for (const Light& light : scene.lights) ++byType[static_cast<int>(light.type)];
  std::printf("lights:           %zu (%zu point, %zu spot, %zu directional)\n", scene.lights.size(), byType[2], byType[1],
              byType[0]);
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    char range[32] = "unbounded";
    if (l.range > 0.0f) std::snprintf(range, sizeof(range), "%.3g m", static_cast<double>(l.range));
    std::printf("  light %-3zu       %s at (%.3g, %.3g, %.3g), range %s, intensity %.3g\n", i, toString(l.type), l.wsPosition.x,
                l.wsPosition.y, l.wsPosition.z, range, l.intensity);
  }
  if (const std::vector<Light> lamps = shadedLamps(scene.lights); !lamps.empty()) {
    // What each lamp's slots draw of the static casters (render/lamp_casters.hpp).
    std::size_t listed = 0, all = 0;
    for (const Light& lamp : lamps)
      for (const std::vector<std::uint32_t>& list :
           instancesInReach(scene, lamp.wsPosition, lampReach(lamp, scene.staticBounds().min, scene.staticBounds().max)))
        listed += list.size();
    for (const StaticMeshSet& set : scene.staticMeshes)
      if (!set.mesh.indices.empty()) all += set.worldFromModel.size() * lamps.size();
    std::printf("lamp casters:     %zu of %zu static instances (over the %zu shaded lamps) within their lamp's reach\n", listed, all,
                lamps.size());
  }
  std::printf("static bounds:    (%.3g, %.3g, %.3g) .. (%.3g, %.3g, %.3g)\n", bounds.min.x, bounds.min.y, bounds.min.z,
              bounds.max.x, bounds.max.y, bounds.max.z);
  if (scene.worldOrigin != glm::dvec3(0.0))  // bounds above are in render space, re-based on it
    std::printf("render origin:    (%.17g, %.17g, %.17g)\n", scene.worldOrigin.x, scene.worldOrigin.y, scene.worldOrigin.z);
  std::printf("camera path:      %.1f s, %zu keys\n", scene.cameraPath.duration(), scene.cameraPath.keys().size());
  std::printf("load time:        %.1f ms\n", loadMs);
  return kExitOk;
}

}  // namespace

CommandRunner addInfoCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "info", "Print the OpenGL vendor, renderer, version and EGL platform; with --scene, what the scene holds");
  auto options = std::make_shared<SceneOptions>();
  auto scene = std::make_shared<std::string>();
  command->add_option("--scene", *scene, "Describe this scene (built-in name or .gltf/.glb/.json file) and its load time");
  command->add_option("--animation", options->animation, "Scene files: the animation to play (name, index or none)");
  command
      ->add_option_function<std::string>(
          "--ground", [options](const std::string& v) { options->ground = v == "on"; }, "Scene files: ground plane on|off")
      ->check(CLI::IsMember({"on", "off"}));
  command->add_option("--lights", options->lamps, "Lamps of the default scene, 0..64 (as render's --lights)")
      ->check(integerRange(0, kMaxDefaultSceneLamps));
  command->add_option("--copies", options->copies, "Copies of the default scene's architecture (as render's --copies)")
      ->check(integerRange(1, 64));
  return [command, options, scene]() {
    (void)command;
    if (!scene->empty()) {
      options->scene = *scene;
      return printSceneInfo(*options);
    }
    HeadlessContext context;
    const ContextInfo& info = context.info();
    GLint maxTexture = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    std::printf("shadowfit %s\n", version());
    std::printf("EGL platform:     %s (%s)\n", info.eglPlatform.c_str(), info.eglVendor.c_str());
    std::printf("GL vendor:        %s\n", info.vendor.c_str());
    std::printf("GL renderer:      %s\n", info.renderer.c_str());
    std::printf("GL version:       %s\n", info.version.c_str());
    std::printf("max texture size: %d\n", maxTexture);
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    std::printf("debug context:    %s\n", (flags & GL_CONTEXT_FLAG_DEBUG_BIT) ? "yes (KHR_debug messages logged)" : "no");
    return kExitOk;
  };
}

}  // namespace shadowfit::cli
