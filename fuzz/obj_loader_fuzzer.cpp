// libFuzzer target for the OBJ cage loader: any bytes through tinyobjloader, our checks, the cage
// analysis and, for a cage it accepts, the ACC patches' stencils and their evaluation. A bad file
// must end in AssetError; anything else (a crash, a sanitizer report, another exception, a leak,
// a hang) is a finding. How to run it: README, "Fuzzing the loader".
#include "asset/asset_error.hpp"
#include "asset/obj_import.hpp"
#include "subdiv/acc_patches.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shadowfit;
  if (size > (4u << 20)) return 0;  // keeps each run far below libFuzzer's memory limit
  try {
    const ObjImportResult imported = importObjCage(std::string_view(reinterpret_cast<const char*>(data), size), {});
    for (const subdiv::AccPatch& p : subdiv::accPatches(controlCage(imported.cage))) (void)p.normal(0.3, 0.6);
  } catch (const AssetError&) {
  }
  return 0;
}
