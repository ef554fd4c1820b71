// `shadowfit view`: the interactive window (src/view/viewer.cpp) with the scene and technique
// options of `render`, and --frames / --screenshot / --script to drive it unattended.
#include "cli/cli_common.hpp"
#include "cli/commands.hpp"

#include "view/viewer.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <regex>

namespace shadowfit::cli {

CommandRunner addViewCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand("view", "Open an interactive window: switch techniques, filters and options live");
  struct Options : SceneOptions {
    TechniqueSpec technique;
    bool inset = false;
    std::string screenshot;
    std::string script;
  };
  auto o = std::make_shared<Options>();
  addSceneOptions(*command, *o);
  addTechniqueOption(*command, o->technique, *o, "fit-shadowed@2048");
  addLampTechniqueOption(*command, *o);
  command->add_flag("--inset", o->inset, "Start with the shadow-map inset shown");
  command->add_option("--screenshot", o->screenshot, "Save the last frame, panel included, as this PNG");
  command->add_option("--script", o->script, "Replay timed key and mouse events from this file (docs/guide/viewer.md: view scripts)");
  // --frames N (from the scene options) quits after N frames; driven runs (--frames or --script)
  // step the animation 1/fps per frame instead of following the wall clock.
  return [o, command]() {
    ViewerOptions options;
    options.width = o->width;
    options.height = o->height;
    options.render = o->renderSettings(o->technique);
    options.render.inset = o->inset;
    options.startTime = o->time;
    options.frames = command->count("--frames") ? o->frames : -1;
    options.stepSeconds = 1.0 / o->fps;
    options.screenshot = o->screenshot;
    if (!o->screenshot.empty()) {
      const std::filesystem::path folder = std::filesystem::path(o->screenshot).parent_path();
      requireWritableFolder(folder.empty() ? "." : folder.string());
    }
    if (!o->script.empty()) {
      try {
        options.script = loadInputScript(o->script);
      } catch (const std::runtime_error& e) {
        throw CommandError(e.what());
      }
    }
    const Scene scene = o->makeScene();
    ViewerSummary summary;
    try {
      summary = runViewer(scene, options);
    } catch (const ViewerError& e) {
      throw CommandError(e.what());
    }
    std::printf("viewed %ld frames of '%s' in %.1f s: mean %.1f ms/frame (%.1f fps)%s%s\n", summary.frames,
                scene.name.c_str(), summary.seconds, summary.meanFrameMs,
                summary.meanFrameMs > 0 ? 1000.0 / summary.meanFrameMs : 0.0, o->screenshot.empty() ? "" : "; screenshot ",
                o->screenshot.c_str());
    return kExitOk;
  };
}

}  // namespace shadowfit::cli
