// The sample models of gltf_builder.hpp.
#include "gltf/gltf_builder.hpp"

#include "report/image.hpp"

#include <cmath>

namespace shadowfit::test {

GltfBuilder skinnedStrip() {
  GltfBuilder b;
  std::vector<float> positions, normals, weights;
  std::vector<std::uint8_t> joints;
  std::vector<std::uint16_t> indices;
  const int rows = 9;
  for (int r = 0; r < rows; ++r) {
    const float y = 0.25f * static_cast<float>(r);
    for (float x : {-0.1f, 0.1f}) {
      positions.insert(positions.end(), {x, y, 0.0f});
      normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
      joints.insert(joints.end(), {0, 1, 0, 0});
      const float tip = y < 1.0f ? 0.0f : (y > 1.0f ? 1.0f : 0.5f);
      weights.insert(weights.end(), {1.0f - tip, tip, 0.0f, 0.0f});
    }
  }
  for (int r = 0; r + 1 < rows; ++r) {
    const auto a = static_cast<std::uint16_t>(2 * r);
    indices.insert(indices.end(), {a, static_cast<std::uint16_t>(a + 1), static_cast<std::uint16_t>(a + 3), a,
                                   static_cast<std::uint16_t>(a + 3), static_cast<std::uint16_t>(a + 2)});
  }
  const int pos = b.addFloats(positions, "VEC3");
  const int nrm = b.addFloats(normals, "VEC3");
  const int jnt = b.addIntegers(joints, "VEC4");
  const int wgt = b.addFloats(weights, "VEC4");
  const int idx = b.addIntegers(indices, "SCALAR");
  b.add("meshes", {{"name", "strip"},
                   {"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wgt}}},
                                    {"indices", idx}}}}});
  // Inverse bind matrices (column-major): root at the origin, tip at y = 1.
  const std::vector<float> ibm = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                                  1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1};
  const int ibmAccessor = b.addFloats(ibm, "MAT4");
  b.add("nodes", {{"name", "root"}, {"children", {1}}});
  b.add("nodes", {{"name", "tip"}, {"translation", {0.0, 1.0, 0.0}}});
  b.add("nodes", {{"name", "strip"}, {"mesh", 0}, {"skin", 0}});
  b.add("skins", {{"joints", {0, 1}}, {"inverseBindMatrices", ibmAccessor}});
  b.json["scenes"] = {{{"nodes", {0, 2}}}};
  b.json["scene"] = 0;

  const float s = std::sqrt(0.5f);
  const int bendTimes = b.addFloats({0.0f, 1.0f, 2.0f}, "SCALAR");
  const int bendValues = b.addFloats({0, 0, 0, 1, 0, 0, s, s, 0, 0, 0, 1}, "VEC4");
  b.add("animations", {{"name", "bend"},
                       {"samplers", {{{"input", bendTimes}, {"output", bendValues}, {"interpolation", "LINEAR"}}}},
                       {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}}}}});
  const int slideValues = b.addFloats({0, 0, 0, 1, 0, 0, 1, 0, 0}, "VEC3");
  b.add("animations", {{"name", "slide"},
                       {"samplers", {{{"input", bendTimes}, {"output", slideValues}, {"interpolation", "STEP"}}}},
                       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}});
  const int cubicTimes = b.addFloats({0.0f, 2.0f}, "SCALAR");
  // Per key: in-tangent, value, out-tangent.
  const int cubicValues = b.addFloats({0, 0, 0, 0, 0, 0, 4, 0, 0, 1, 0, 0, 2, 0, 0, 0, 0, 0}, "VEC3");
  b.add("animations", {{"name", "cubic"},
                       {"samplers", {{{"input", cubicTimes}, {"output", cubicValues}, {"interpolation", "CUBICSPLINE"}}}},
                       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}});
  return b;
}

GltfBuilder texturedQuad() {
  GltfBuilder b;
  const std::vector<std::uint8_t> texels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  const std::vector<std::uint8_t> png = encodePng(Image{2, 2, texels});
  const int imageView = b.addView(png.data(), png.size());
  const int pos = b.addFloats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3");
  const int nrm = b.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int uv = b.addFloats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
  const int idx = b.addIntegers(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, "SCALAR");
  b.add("images", {{"bufferView", imageView}, {"mimeType", "image/png"}});
  b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}});
  b.add("textures", {{"source", 0}, {"sampler", 0}});
  b.add("materials", {{"name", "checker"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  b.add("meshes", {{"name", "quad"},
                   {"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}},
                                    {"indices", idx}, {"material", 0}}}}});
  b.add("nodes", {{"name", "quad"}, {"mesh", 0}});
  b.json["scenes"] = {{{"nodes", {0}}}};
  return b;
}

GltfBuilder grid(std::size_t triangles) {
  GltfBuilder b;
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(triangles) / 2.0)));
  const std::size_t n = side + 1;
  std::vector<float> positions, normals;
  positions.reserve(n * n * 3);
  normals.reserve(n * n * 3);
  for (std::size_t z = 0; z < n; ++z)
    for (std::size_t x = 0; x < n; ++x) {
      const float fx = static_cast<float>(x) / static_cast<float>(side) * 20.0f - 10.0f;
      const float fz = static_cast<float>(z) / static_cast<float>(side) * 20.0f - 10.0f;
      const float h = 0.5f * std::sin(fx) * std::cos(fz);
      positions.insert(positions.end(), {fx, h, fz});
      const float dx = 0.5f * std::cos(fx) * std::cos(fz), dz = -0.5f * std::sin(fx) * std::sin(fz);
      const float len = std::sqrt(dx * dx + 1.0f + dz * dz);
      normals.insert(normals.end(), {-dx / len, 1.0f / len, -dz / len});
    }
  std::vector<std::uint32_t> indices;
  indices.reserve(side * side * 6);
  for (std::size_t z = 0; z < side; ++z)
    for (std::size_t x = 0; x < side; ++x) {
      const auto a = static_cast<std::uint32_t>(z * n + x), c = static_cast<std::uint32_t>((z + 1) * n + x);
      indices.insert(indices.end(), {a, c, a + 1, a + 1, c, c + 1});
    }
  const int pos = b.addFloats(positions, "VEC3");
  const int nrm = b.addFloats(normals, "VEC3");
  const int idx = b.addIntegers(indices, "SCALAR");
  b.add("meshes", {{"name", "grid"}, {"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"indices", idx}}}}});
  b.add("nodes", {{"name", "grid"}, {"mesh", 0}});
  b.json["scenes"] = {{{"nodes", {0}}}};
  return b;
}

}  // namespace shadowfit::test
