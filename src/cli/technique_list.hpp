// The technique lists of `compare` (and later `bench`): TECHNIQUE@RES[/FILTER],... e.g.
// "basic@1024,basic@2048". Techniques and filters that later issues add join the same syntax.
#pragma once

#include "report/compare_report.hpp"

#include <string>
#include <vector>

namespace shadowfit::cli {

// Throws std::invalid_argument with a one-line message naming the bad entry.
std::vector<TechniqueSpec> parseTechniqueList(const std::string& text);

const std::vector<std::string>& knownTechniques();
const std::vector<std::string>& knownFilters();

}  // namespace shadowfit::cli
