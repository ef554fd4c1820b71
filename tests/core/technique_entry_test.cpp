// The one technique grammar, TECH@[Kx]RES[/FILTER][+FLAG...], as the installed headers offer it to
// an engine's config files: the light's entries (shadowfit/names.hpp) and the lamps'
// (shadowfit/lamp_shadow_settings.hpp). GL-free.
#include <shadowfit/lamp_shadow_settings.hpp>
#include <shadowfit/names.hpp>

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace shadowfit {
namespace {

std::string refusal(const std::string& text, const std::vector<std::string>& callerFlags = {}) {
  try {
    parseTechniqueEntry(text, callerFlags);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(TechniqueEntry, ReadsEveryPartAndWritesItBackInOneSpelling) {
  const TechniqueEntry e = parseTechniqueEntry("fit-shadowed@4x1024/pcf5+nosnap");
  EXPECT_EQ(e.technique, FitTechnique::ShadowedPixels);
  EXPECT_EQ(e.partitions, 4);
  EXPECT_EQ(e.shadowResolution, 1024);
  EXPECT_EQ(e.filter.name(), "pcf5");
  EXPECT_EQ(e.stabilize, Stabilize::Off);
  EXPECT_FALSE(e.warp);
  EXPECT_EQ(e.text(), "fit-shadowed@4x1024/pcf5+nosnap");
  // K = 1, the point filter and an unnamed stabilizer are left unsaid; flags keep one order.
  EXPECT_EQ(parseTechniqueEntry("basic@1x2048/point").text(), "basic@2048");
  EXPECT_EQ(parseTechniqueEntry("fit-visible@2048+warp+snap").text(), "fit-visible@2048+snap+warp");
  EXPECT_FALSE(parseTechniqueEntry("lispsm@512").stabilize.has_value());
  // The caller's flags pass through, in order, for the caller to read.
  const TechniqueEntry culled = parseTechniqueEntry("csm@4x512+culled", {"layered", "culled"});
  EXPECT_EQ(culled.callerFlags, std::vector<std::string>{"culled"});
  EXPECT_EQ(culled.text(), "csm@4x512+culled");
}

TEST(TechniqueEntry, AppliesOnlyWhatItNamesToTheSettings) {
  LightFitSettings base;
  base.bias.constantTexels = 3.0f;
  base.stabilize = Stabilize::Off;
  const LightFitSettings applied = parseTechniqueEntry("csm@3x512/gauss5").appliedTo(base);
  EXPECT_EQ(applied.technique, FitTechnique::Cascades);
  EXPECT_EQ(applied.partitions, 3);
  EXPECT_EQ(applied.shadowResolution, 512);
  EXPECT_EQ(applied.filter.name(), "gauss5");
  EXPECT_EQ(applied.stabilize, Stabilize::Off) << "no +snap: the settings' own";
  EXPECT_EQ(applied.bias.constantTexels, 3.0f);
  EXPECT_EQ(parseTechniqueEntry("fit-visible@512+snap+warp").appliedTo(base).stabilize, Stabilize::Snap);
  EXPECT_TRUE(parseTechniqueEntry("fit-visible@512+warp").appliedTo(base).warp);
  EXPECT_EQ(parseTechniqueEntry("fit-shadowed@512+coarse-auto").appliedTo(base).research.coarsePass, CoarsePass::Auto);
  EXPECT_EQ(parseTechniqueEntry("fit-shadowed@512+coarse-auto").text(), "fit-shadowed@512+coarse-auto");
  EXPECT_FALSE(findProblem(parseTechniqueEntry("fit-shadowed@4x1024/pcf5").appliedTo(LightFitSettings{})));
  // of() is appliedTo's inverse: the settings written back as their entry.
  for (const char* text : {"basic@2048", "fit-shadowed@4x1024/pcf5+nosnap", "fit-visible@1024+warp", "fit-shadowed@512+coarse-auto"})
    EXPECT_EQ(TechniqueEntry::of(parseTechniqueEntry(text).appliedTo(LightFitSettings{})).text(), text);
}

TEST(TechniqueEntry, RefusesABadEntryWithOneLineNamingItAndWhy) {
  EXPECT_EQ(refusal("fit-shadowed"), "'fit-shadowed': names no resolution: write fit-shadowed@2048 (TECH@[Kx]RES[/FILTER][+FLAG...])");
  EXPECT_EQ(refusal("fit-all@1024").rfind("'fit-all@1024': unknown technique 'fit-all' (TECH@[Kx]RES[/FILTER][+FLAG...]; techniques: basic, ", 0), 0u)
      << refusal("fit-all@1024");
  for (const char* bad : {"basic@1000", "basic@32", "basic@32768", "basic@01024", "basic@+1024", "basic@", "basic@1e3"})
    EXPECT_NE(refusal(bad).find("the resolution must be a power of two in 64..16384"), std::string::npos) << bad << ": " << refusal(bad);
  for (const char* bad : {"csm@9x1024", "csm@0x1024", "csm@x1024", "csm@2.5x1024"})
    EXPECT_NE(refusal(bad).find("the layer count K must be 1..8"), std::string::npos) << bad << ": " << refusal(bad);
  EXPECT_EQ(refusal("basic@1024/pcf4").rfind("'basic@1024/pcf4': unknown filter 'pcf4' (filters: point, bilinear, ", 0), 0u);
  EXPECT_EQ(refusal("basic@1024+culled", {"per-layer", "culled"}), "accepted");
  EXPECT_EQ(refusal("basic@1024+fast", {"culled"}),
            "'basic@1024+fast': unknown flag '+fast' (flags: +snap, +nosnap, +warp, +coarse-auto, +coarse-always, +culled)");
  EXPECT_EQ(refusal("basic@1024+culled"), "'basic@1024+culled': unknown flag '+culled' (flags: +snap, +nosnap, +warp, +coarse-auto, +coarse-always)");
  EXPECT_EQ(refusal("fit-shadowed@1024+coarse-auto+coarse-always"),
            "'fit-shadowed@1024+coarse-auto+coarse-always': +coarse-auto and +coarse-always contradict each other");
  EXPECT_EQ(refusal("basic@1024+warp+warp"), "'basic@1024+warp+warp': +warp is given twice");
  EXPECT_EQ(refusal("basic@1024+snap+nosnap"), "'basic@1024+snap+nosnap': +snap and +nosnap contradict each other");
  EXPECT_EQ(refusal("basic@1024+off"), "'basic@1024+off': +off is spelled +nosnap (the crop left free between frames)");
  EXPECT_NE(refusal("basic@1024+"), "accepted");
}

// The lamps' entries are the same grammar: a rule for TECH, the atlas' side (or a per-light map's)
// for RES, the lookup's filter, then flags; uncached under every rule unless +cache.
TEST(TechniqueEntry, TheLampsEntriesShareTheGrammarAndItsDefaults) {
  const std::optional<LampShadowSettings> lamps = parseLampShadows("fit-atlas@8192/pcf5+shadowed");
  ASSERT_TRUE(lamps);
  EXPECT_EQ(lamps->rule, LampShadowRule::FitAtlas);
  EXPECT_EQ(lamps->resolution, 8192);
  EXPECT_EQ(lamps->filter.name(), "pcf5");
  EXPECT_TRUE(lamps->keepShadowed);
  EXPECT_EQ(toString(*lamps), "fit-atlas@8192/pcf5+shadowed");
  for (const char* rule : {"per-light@1024", "atlas@8192", "fit-atlas@8192"}) {
    EXPECT_FALSE(parseLampShadows(rule)->cache) << rule;
    EXPECT_EQ(toString(*parseLampShadows(rule)), rule);
    EXPECT_TRUE(parseLampShadows(std::string(rule) + "+cache")->cache) << rule;
  }
  EXPECT_FALSE(LampShadowSettings{}.cache) << "the struct's default is the grammar's";
  EXPECT_FALSE(parseLampShadows("fit-shadowed@2048")) << "a light's entry names no lamp rule";
  EXPECT_THROW(parseLampShadows("atlas@1000"), std::invalid_argument);
}

}  // namespace
}  // namespace shadowfit
