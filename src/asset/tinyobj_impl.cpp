// The one translation unit that compiles tinyobjloader's parser (the Debian package ships it as a
// header with the implementation behind TINYOBJLOADER_IMPLEMENTATION): built with our sanitizers
// and fuzz instrumentation like the rest of the loaders.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
