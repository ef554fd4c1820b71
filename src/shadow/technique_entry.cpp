// One light's technique as one entry, TECH@[Kx]RES[/FILTER][+FLAG...] (include/shadowfit/names.hpp).
#include <shadowfit/names.hpp>

#include <algorithm>
#include <set>
#include <stdexcept>

namespace shadowfit {
namespace {

constexpr const char* kGrammar = "TECH@[Kx]RES[/FILTER][+FLAG...]";

std::string joined(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

std::invalid_argument refusal(std::string_view entry, const std::string& why) {
  return std::invalid_argument("'" + std::string(entry) + "': " + why);
}

bool digitsOnly(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}


// The flags after the first '+', each once; +snap and +nosnap exclude each other.
void takeFlags(std::string_view entry, std::string_view flags, const std::vector<std::string>& callerFlags, TechniqueEntry& out) {
  std::set<std::string> seen;
  std::size_t from = 0;
  while (from <= flags.size()) {
    const std::size_t next = std::min(flags.find('+', from), flags.size());
    const std::string flag(flags.substr(from, next - from));
    from = next + 1;
    if (!seen.insert(flag).second) throw refusal(entry, "+" + flag + " is given twice");
    if (flag == "snap" || flag == "nosnap") {
      if (out.stabilize) throw refusal(entry, "+snap and +nosnap contradict each other");
      out.stabilize = flag == "snap" ? Stabilize::Snap : Stabilize::Off;
    } else if (flag == "warp") {
      out.warp = true;
    } else if (flag == "coarse-auto" || flag == "coarse-always") {
      if (out.coarsePass) throw refusal(entry, "+coarse-auto and +coarse-always contradict each other");
      out.coarsePass = flag == "coarse-auto" ? CoarsePass::Auto : CoarsePass::Always;
    } else if (std::find(callerFlags.begin(), callerFlags.end(), flag) != callerFlags.end()) {
      out.callerFlags.push_back(flag);
    } else if (flag == "off") {
      throw refusal(entry, "+off is spelled +nosnap (the crop left free between frames)");
    } else {
      std::vector<std::string> known = {"snap", "nosnap", "warp", "coarse-auto", "coarse-always"};
      known.insert(known.end(), callerFlags.begin(), callerFlags.end());
      throw refusal(entry, "unknown flag '+" + flag + "' (flags: +" + joined(known, ", +") + ")");
    }
  }
}

}  // namespace

std::optional<int> parseShadowResolution(std::string_view text) {
  const int n = digitsOnly(text) && text.size() <= 5 && text.front() != '0' ? std::stoi(std::string(text)) : 0;
  if (n < 64 || n > 16384 || (n & (n - 1)) != 0) return std::nullopt;
  return n;
}

TechniqueEntry parseTechniqueEntry(std::string_view text, const std::vector<std::string>& callerFlags) {
  TechniqueEntry out;
  const std::size_t plus = text.find('+');
  const std::string_view body = text.substr(0, plus);
  const std::size_t at = body.find('@');
  const std::string_view name = body.substr(0, std::min(at, body.find('/')));
  const std::optional<FitTechnique> technique = fromString<FitTechnique>(name);
  if (!technique)
    throw refusal(text, "unknown technique '" + std::string(name) + "' (" + kGrammar + "; techniques: " +
                            joined(namesOf<FitTechnique>(), ", ") + ")");
  out.technique = *technique;
  if (at == std::string_view::npos)
    throw refusal(text, "names no resolution: write " + std::string(name) + "@2048 (" + kGrammar + ")");
  const std::size_t slash = body.find('/', at);
  std::string_view size = body.substr(at + 1, slash == std::string_view::npos ? std::string_view::npos : slash - at - 1);
  if (const std::size_t x = size.find('x'); x != std::string_view::npos) {
    const std::string_view count = size.substr(0, x);
    out.partitions = digitsOnly(count) && count.size() <= 2 ? std::stoi(std::string(count)) : 0;
    if (out.partitions < 1 || out.partitions > kMaxPartitions)
      throw refusal(text, "the layer count K must be 1.." + std::to_string(kMaxPartitions) + ", got '" + std::string(count) + "'");
    size = size.substr(x + 1);
  }
  const std::optional<int> resolution = parseShadowResolution(size);
  if (!resolution) throw refusal(text, "the resolution must be a power of two in 64..16384, got '" + std::string(size) + "'");
  out.shadowResolution = *resolution;
  if (slash != std::string_view::npos) {
    const std::string filter(body.substr(slash + 1));
    const std::optional<ShadowFilter> parsed = ShadowFilter::parse(filter);
    if (!parsed) throw refusal(text, "unknown filter '" + filter + "' (filters: " + joined(ShadowFilter::names(), ", ") + ")");
    out.filter = *parsed;
  }
  if (plus != std::string_view::npos) takeFlags(text, text.substr(plus + 1), callerFlags, out);
  return out;
}

TechniqueEntry TechniqueEntry::of(const LightFitSettings& settings) {
  const LightFitSettings defaults;
  TechniqueEntry entry;
  entry.technique = settings.technique;
  entry.partitions = settings.partitions;
  entry.shadowResolution = settings.shadowResolution;
  entry.filter = settings.filter;
  if (settings.stabilize != defaults.stabilize) entry.stabilize = settings.stabilize;
  entry.warp = settings.warp;
  if (settings.research.coarsePass != defaults.research.coarsePass) entry.coarsePass = settings.research.coarsePass;
  return entry;
}

LightFitSettings TechniqueEntry::appliedTo(LightFitSettings settings) const {
  settings.technique = technique;
  settings.partitions = partitions;
  settings.shadowResolution = shadowResolution;
  settings.filter = filter;
  if (stabilize) settings.stabilize = *stabilize;
  if (warp) settings.warp = true;
  if (coarsePass) settings.research.coarsePass = *coarsePass;
  return settings;
}

std::string TechniqueEntry::text() const {
  std::string out = std::string(toString(technique)).append("@");
  if (partitions > 1) out.append(std::to_string(partitions)).append("x");
  out += std::to_string(shadowResolution);
  if (filter.kind != ShadowFilter::Kind::Point) out.append("/").append(filter.name());
  if (stabilize) out += *stabilize == Stabilize::Snap ? "+snap" : "+nosnap";
  if (warp) out += "+warp";
  if (coarsePass) out += *coarsePass == CoarsePass::Auto ? "+coarse-auto" : "+coarse-always";
  for (const std::string& flag : callerFlags) out.append("+").append(flag);
  return out;
}

}  // namespace shadowfit
