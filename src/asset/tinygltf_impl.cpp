// tinygltf's implementation, compiled here from Debian's header (libtinygltf-dev) rather than
// linked from libtinygltf.so: the fuzzing and sanitizer builds then instrument the parser too, and
// the options are ours. TINYGLTF_NO_STB_IMAGE and TINYGLTF_NO_STB_IMAGE_WRITE are set for every
// file that includes the header (CMakeLists.txt): images are decoded by our callback
// (src/asset/gltf_document.cpp), which checks their size first, and tinygltf writes no images.
#define TINYGLTF_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wold-style-cast"
#endif
#include <tiny_gltf.h>
