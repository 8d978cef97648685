#include "scene/GltfAccessorReader.h"

#include <algorithm>
#include <cstring>

namespace ppfx::deferred {

namespace {

std::string accessorPath(int accessor) {
    return "accessors[" + std::to_string(accessor) + "]";
}

template <typename T>
T load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof(T)); // strides need not keep elements aligned
    return v;
}

float componentAsFloat(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        const float v = load<std::uint8_t>(p);
        return normalized ? v / 255.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const float v = load<std::int8_t>(p);
        return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        const float v = load<std::uint16_t>(p);
        return normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        const float v = load<std::int16_t>(p);
        return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        const auto v = static_cast<float>(load<std::uint32_t>(p));
        return normalized ? v / 4294967295.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
        const auto v = static_cast<float>(load<std::int32_t>(p));
        return normalized ? std::max(v / 2147483647.0f, -1.0f) : v;
    }
    default:
        return 0.0f;
    }
}

} // namespace

std::optional<GltfAccessorReader::Layout> GltfAccessorReader::layout(int accessorIndex,
                                                                     const std::string& jsonPath) {
    if (accessorIndex < 0 || accessorIndex >= static_cast<int>(model_.accessors.size())) {
        report_.error("PPD013", jsonPath,
                      "accessor " + std::to_string(accessorIndex) + " does not exist (the file has " +
                          std::to_string(model_.accessors.size()) + ")");
        return std::nullopt;
    }
    const tinygltf::Accessor& accessor = model_.accessors[accessorIndex];
    const std::string path = accessorPath(accessorIndex);
    if (accessor.sparse.isSparse) {
        report_.error("PPD008", path, "sparse accessors are not supported (used by " + jsonPath + ")");
        return std::nullopt;
    }
    const int componentSize =
        tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
    if (componentSize <= 0 || components <= 0) {
        report_.error("PPD009", path,
                      "unknown component type " + std::to_string(accessor.componentType) + " or type " +
                          std::to_string(accessor.type));
        return std::nullopt;
    }
    Layout out;
    out.count = accessor.count;
    out.components = components;
    out.componentType = accessor.componentType;
    out.normalized = accessor.normalized;
    const std::size_t elementSize = static_cast<std::size_t>(componentSize) * components;
    out.stride = elementSize;
    if (accessor.bufferView < 0) {
        return out; // all zeros
    }
    if (accessor.bufferView >= static_cast<int>(model_.bufferViews.size())) {
        report_.error("PPD013", path,
                      "buffer view " + std::to_string(accessor.bufferView) + " does not exist");
        return std::nullopt;
    }
    const tinygltf::BufferView& view = model_.bufferViews[accessor.bufferView];
    const std::string viewPath = "bufferViews[" + std::to_string(accessor.bufferView) + "]";
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model_.buffers.size())) {
        report_.error("PPD013", viewPath, "buffer " + std::to_string(view.buffer) + " does not exist");
        return std::nullopt;
    }
    const std::vector<unsigned char>& buffer = model_.buffers[view.buffer].data;
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset) {
        report_.error("PPD007", viewPath,
                      "bytes " + std::to_string(view.byteOffset) + " to " +
                          std::to_string(view.byteOffset + view.byteLength) + " lie outside buffer " +
                          std::to_string(view.buffer) + " of " + std::to_string(buffer.size()) + " bytes");
        return std::nullopt;
    }
    const int stride = accessor.ByteStride(view);
    if (stride <= 0 || (view.byteStride != 0 && static_cast<std::size_t>(stride) < elementSize)) {
        report_.error("PPD007", viewPath,
                      "byte stride " + std::to_string(view.byteStride) + " does not fit elements of " +
                          std::to_string(elementSize) + " bytes of " + path);
        return std::nullopt;
    }
    out.stride = static_cast<std::size_t>(stride);
    if (accessor.count > 0) {
        // Compare without overflow: the last element must end inside the view.
        const std::size_t span = accessor.byteOffset;
        const bool inside = span <= view.byteLength &&
                            (accessor.count - 1) <= (view.byteLength - span) / out.stride &&
                            (accessor.count - 1) * out.stride + elementSize <= view.byteLength - span;
        if (!inside) {
            report_.error("PPD007", path,
                          std::to_string(accessor.count) + " elements from byte " + std::to_string(span) +
                              " with stride " + std::to_string(out.stride) + " reach past the " +
                              std::to_string(view.byteLength) + " bytes of " + viewPath);
            return std::nullopt;
        }
    }
    out.data = buffer.data() + view.byteOffset + accessor.byteOffset;
    return out;
}

std::optional<std::vector<float>> GltfAccessorReader::floats(int accessor, int components,
                                                             const std::string& jsonPath) {
    const std::optional<Layout> l = layout(accessor, jsonPath);
    if (!l) {
        return std::nullopt;
    }
    if (l->components != components) {
        report_.error("PPD009", jsonPath,
                      accessorPath(accessor) + " has " + std::to_string(l->components) +
                          " components per element, this attribute needs " + std::to_string(components));
        return std::nullopt;
    }
    std::vector<float> out(l->count * static_cast<std::size_t>(components), 0.0f);
    if (l->data == nullptr) {
        return out;
    }
    const std::size_t componentSize = static_cast<std::size_t>(
        tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(l->componentType)));
    for (std::size_t i = 0; i < l->count; ++i) {
        const unsigned char* element = l->data + i * l->stride;
        for (int c = 0; c < components; ++c) {
            out[i * components + c] =
                componentAsFloat(element + c * componentSize, l->componentType, l->normalized);
        }
    }
    return out;
}

std::optional<std::vector<std::uint32_t>> GltfAccessorReader::indices(int accessor,
                                                                      const std::string& jsonPath) {
    const std::optional<Layout> l = layout(accessor, jsonPath);
    if (!l) {
        return std::nullopt;
    }
    const bool unsignedInteger = l->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                 l->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                                 l->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    if (l->components != 1 || !unsignedInteger) {
        report_.error("PPD009", jsonPath,
                      "index " + accessorPath(accessor) +
                          " must be SCALAR of unsigned byte, short or int (component type " +
                          std::to_string(l->componentType) + ")");
        return std::nullopt;
    }
    std::vector<std::uint32_t> out(l->count, 0);
    if (l->data == nullptr) {
        return out;
    }
    for (std::size_t i = 0; i < l->count; ++i) {
        const unsigned char* p = l->data + i * l->stride;
        switch (l->componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            out[i] = load<std::uint8_t>(p);
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            out[i] = load<std::uint16_t>(p);
            break;
        default:
            out[i] = load<std::uint32_t>(p);
            break;
        }
    }
    return out;
}

} // namespace ppfx::deferred
