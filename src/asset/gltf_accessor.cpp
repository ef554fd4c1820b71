#include "asset/gltf_accessor.hpp"

#include "asset/asset_error.hpp"

#include <cmath>
#include <cstring>

namespace shadowfit {
namespace {

int componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

int typeComponents(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;  // MAT2 / MAT3 have column padding rules; nothing we read uses them
  }
}

const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index, const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    throw AssetError(what + ": accessor " + std::to_string(index) + " does not exist");
  return model.accessors[static_cast<std::size_t>(index)];
}

// Where `count` elements of `elementBytes` start in memory, after checking that all of them lie
// inside buffer view `viewIndex` (from `offset`) and the view inside its buffer.
struct StridedSource {
  const std::uint8_t* data = nullptr;
  std::size_t stride = 0;
};

StridedSource locate(const tinygltf::Model& model, int viewIndex, std::uint64_t offset, std::uint64_t count,
                     std::uint64_t elementBytes, const std::string& what) {
  if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model.bufferViews.size())
    throw AssetError(what + ": buffer view " + std::to_string(viewIndex) + " does not exist");
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(viewIndex)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
    throw AssetError(what + ": buffer view " + std::to_string(viewIndex) + " names a missing buffer");
  const std::vector<unsigned char>& buffer = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
    throw AssetError(what + ": buffer view " + std::to_string(viewIndex) + " is past the end of buffer " +
                     std::to_string(view.buffer) + " (" + std::to_string(buffer.size()) + " bytes)");
  if (view.byteStride > 252)
    throw AssetError(what + ": buffer view " + std::to_string(viewIndex) + " has a byte stride over glTF's 252");
  if (offset > view.byteLength)
    throw AssetError(what + ": byte offset " + std::to_string(offset) + " is past the end of buffer view " +
                     std::to_string(viewIndex));
  const std::uint64_t stride = view.byteStride ? view.byteStride : elementBytes;
  if (stride < elementBytes)
    throw AssetError(what + ": byte stride " + std::to_string(stride) + " is smaller than an element (" +
                     std::to_string(elementBytes) + " bytes)");
  if (count > 0) {
    const std::uint64_t end = offset + (count - 1) * stride + elementBytes;  // count and stride are capped
    if (end > view.byteLength)
      throw AssetError(what + ": " + std::to_string(count) + " elements need " + std::to_string(end) +
                       " bytes, past the end of buffer view " + std::to_string(viewIndex) + " (" +
                       std::to_string(view.byteLength) + " bytes)");
  }
  return {buffer.data() + view.byteOffset + offset, static_cast<std::size_t>(stride)};
}

template <typename T>
T load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

double componentValue(const std::uint8_t* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? load<std::uint8_t>(p) / 255.0 : load<std::uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return normalized ? std::max(load<std::int8_t>(p) / 127.0, -1.0) : load<std::int8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return normalized ? load<std::uint16_t>(p) / 65535.0 : load<std::uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return normalized ? std::max(load<std::int16_t>(p) / 32767.0, -1.0) : load<std::int16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load<std::uint32_t>(p);
    case TINYGLTF_COMPONENT_TYPE_INT: return load<std::int32_t>(p);
    default: return 0.0;
  }
}

// Reads an accessor (dense part, then sparse substitutions) through `convert`.
template <typename Out, typename Convert>
std::vector<Out> readAccessor(const tinygltf::Model& model, int index, int components, const std::string& what,
                              Convert convert) {
  const tinygltf::Accessor& a = accessorAt(model, index, what);
  const int bytes = componentBytes(a.componentType);
  const int found = typeComponents(a.type);
  if (bytes == 0) throw AssetError(what + ": accessor " + std::to_string(index) + " has an invalid component type");
  if (found != components)
    throw AssetError(what + ": accessor " + std::to_string(index) + " has " + std::to_string(found) +
                     " components per element, expected " + std::to_string(components));
  const std::uint64_t count = accessorCount(model, index, what);
  const std::uint64_t elementBytes = static_cast<std::uint64_t>(bytes) * static_cast<std::uint64_t>(components);
  std::vector<Out> out;
  if (a.bufferView >= 0) {
    const StridedSource src = locate(model, a.bufferView, a.byteOffset, count, elementBytes, what);
    out.resize(static_cast<std::size_t>(count * static_cast<std::uint64_t>(components)));
    for (std::size_t e = 0; e < count; ++e)
      for (int c = 0; c < components; ++c)
        out[e * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
            convert(src.data + e * src.stride + static_cast<std::size_t>(c * bytes), a.componentType, a.normalized);
  } else {
    // Zeros (sparse substitutions follow): no data bounds the count, so cap it separately.
    if (count > kMaxZeroAccessorElements)
      throw AssetError(what + ": accessor " + std::to_string(index) + " without a buffer view claims " +
                       std::to_string(count) + " elements, over the limit of " + std::to_string(kMaxZeroAccessorElements));
    out.assign(static_cast<std::size_t>(count * static_cast<std::uint64_t>(components)), Out{});
  }
  if (a.sparse.isSparse) {
    const std::string sparseWhat = what + " (sparse)";
    const auto sparseCount = static_cast<std::uint64_t>(std::max(a.sparse.count, 0));
    if (sparseCount > count) throw AssetError(sparseWhat + ": more substitutions than elements");
    const int indexType = a.sparse.indices.componentType;
    const int indexBytes = componentBytes(indexType);
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      throw AssetError(sparseWhat + ": indices are not unsigned integers");
    const StridedSource indices = locate(model, a.sparse.indices.bufferView, a.sparse.indices.byteOffset, sparseCount,
                                         static_cast<std::uint64_t>(indexBytes), sparseWhat);
    const StridedSource values =
        locate(model, a.sparse.values.bufferView, a.sparse.values.byteOffset, sparseCount, elementBytes, sparseWhat);
    for (std::size_t s = 0; s < sparseCount; ++s) {
      const auto target = static_cast<std::uint64_t>(componentValue(indices.data + s * static_cast<std::size_t>(indexBytes), indexType, false));
      if (target >= count) throw AssetError(sparseWhat + ": index " + std::to_string(target) + " is past the accessor");
      for (int c = 0; c < components; ++c)
        out[static_cast<std::size_t>(target) * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
            convert(values.data + s * elementBytes + static_cast<std::size_t>(c * bytes), a.componentType, a.normalized);
    }
  }
  return out;
}

}  // namespace

std::size_t accessorCount(const tinygltf::Model& model, int index, const std::string& what) {
  const tinygltf::Accessor& a = accessorAt(model, index, what);
  if (a.count > kMaxAccessorElements)
    throw AssetError(what + ": accessor " + std::to_string(index) + " claims " + std::to_string(a.count) +
                     " elements, over the limit of " + std::to_string(kMaxAccessorElements));
  return a.count;
}

std::vector<float> readAccessorFloats(const tinygltf::Model& model, int index, int components,
                                      const std::string& what) {
  return readAccessor<float>(model, index, components, what, [](const std::uint8_t* p, int type, bool normalized) {
    return static_cast<float>(componentValue(p, type, normalized));
  });
}

std::vector<std::uint32_t> readAccessorUInts(const tinygltf::Model& model, int index, int components,
                                             const std::string& what) {
  const tinygltf::Accessor& a = accessorAt(model, index, what);
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    throw AssetError(what + ": accessor " + std::to_string(index) + " is not of an unsigned integer type");
  return readAccessor<std::uint32_t>(model, index, components, what, [](const std::uint8_t* p, int type, bool) {
    return static_cast<std::uint32_t>(componentValue(p, type, false));
  });
}

}  // namespace shadowfit
