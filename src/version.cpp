#include <shadowfit/version.hpp>

namespace shadowfit {

const char* version() { return SHADOWFIT_VERSION_STRING; }

}  // namespace shadowfit
