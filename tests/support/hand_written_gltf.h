#pragma once
/// \file hand_written_gltf.h
/// glTF files written as JSON by hand, so the reader is checked against a writer that is
/// not ours.

#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace skinpose::test {

inline std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned n = (bytes[i] << 16) | ((i + 1 < bytes.size() ? bytes[i + 1] : 0) << 8) | (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += alphabet[(n >> 18) & 63];
    out += alphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[n & 63] : '=';
  }
  return out;
}

template <typename T>
std::size_t append(std::vector<unsigned char>& buffer, const std::vector<T>& values) {
  const std::size_t offset = buffer.size();
  const auto* raw = reinterpret_cast<const unsigned char*>(values.data());
  buffer.insert(buffer.end(), raw, raw + values.size() * sizeof(T));
  return offset;
}

/// A three-joint arm (root → elbow → hand) skinning a strip of four vertices, written as
/// glTF JSON by hand so the reader is checked against an independent writer. With
/// `animated`, two animations: "bend" turns the elbow 90° about +Z over 1 s (LINEAR) while
/// the root rises 4 along +Z (CUBICSPLINE, zero tangents); "jump" moves the root by
/// (0,0,5) at 0.5 s (STEP).
struct HandWrittenSkin {
  std::vector<float> positions = {0, 0, 0, 1, 0, 0, 2, 0, 0, 1, 1, 0};
  std::vector<std::uint16_t> indices = {0, 1, 3, 1, 2, 3};
  std::vector<std::uint8_t> joints = {0, 0, 0, 0, 0, 1, 0, 0, 1, 2, 0, 0, 1, 2, 0, 0};
  std::vector<float> weights = {1.0f, 0, 0, 0, 0.25f, 0.75f, 0, 0, 0.5f, 0.5f, 0, 0, 0.125f, 0.875f, 0, 0};
  // Joints at x = 0, 1, 2: inverse bind = translate(-x). Column-major.
  std::vector<float> inverse_bind = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                                     1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1,
                                     1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -2, 0, 0, 1};

  std::string json(bool animated = false) const {
    std::vector<unsigned char> buffer;
    const std::size_t p = append(buffer, positions), i = append(buffer, indices);
    buffer.resize(buffer.size() + 4 - buffer.size() % 4, 0);
    const std::size_t j = append(buffer, joints), w = append(buffer, weights), m = append(buffer, inverse_bind);
    const float half = 0.70710678f;
    const std::size_t t = append(buffer, std::vector<float>{0, 1}), r = append(buffer, std::vector<float>{0, 0, 0, 1, 0, 0, half, half});
    const std::size_t c = append(buffer, std::vector<float>{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 0, 0});  // (in, value, out) per key
    const std::size_t st = append(buffer, std::vector<float>{0, 0.5f}), sv = append(buffer, std::vector<float>{0, 0, 0, 0, 0, 5});
    const std::string animations = !animated ? std::string() : fmt::format(R"(,
  "animations": [
    {{"name": "bend", "samplers": [{{"input": 5, "output": 6}}, {{"input": 5, "output": 7, "interpolation": "CUBICSPLINE"}}],
     "channels": [{{"sampler": 0, "target": {{"node": 2, "path": "rotation"}}}}, {{"sampler": 1, "target": {{"node": 1, "path": "translation"}}}}]}},
    {{"name": "jump", "samplers": [{{"input": 8, "output": 9, "interpolation": "STEP"}}],
     "channels": [{{"sampler": 0, "target": {{"node": 1, "path": "translation"}}}}]}}])");
    return fmt::format(R"({{
  "asset": {{"version": "2.0"}},
  "scene": 0, "scenes": [{{"nodes": [0, 1]}}],
  "nodes": [
    {{"name": "arm", "mesh": 0, "skin": 0, "translation": [100, 0, 0]}},
    {{"name": "root", "children": [2]}},
    {{"name": "elbow", "translation": [1, 0, 0], "children": [3]}},
    {{"name": "hand", "translation": [1, 0, 0]}}],
  "skins": [{{"joints": [1, 2, 3], "inverseBindMatrices": 4}}],
  "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "JOINTS_0": 2, "WEIGHTS_0": 3}}, "indices": 1}}]}}],
  "buffers": [{{"byteLength": {}, "uri": "data:application/octet-stream;base64,{}"}}],
  "bufferViews": [
    {{"buffer": 0, "byteOffset": {}, "byteLength": 48}}, {{"buffer": 0, "byteOffset": {}, "byteLength": 12}},
    {{"buffer": 0, "byteOffset": {}, "byteLength": 16}}, {{"buffer": 0, "byteOffset": {}, "byteLength": 64}},
    {{"buffer": 0, "byteOffset": {}, "byteLength": 192}}, {{"buffer": 0, "byteOffset": {}, "byteLength": 8}},
    {{"buffer": 0, "byteOffset": {}, "byteLength": 32}}, {{"buffer": 0, "byteOffset": {}, "byteLength": 72}},
    {{"buffer": 0, "byteOffset": {}, "byteLength": 8}}, {{"buffer": 0, "byteOffset": {}, "byteLength": 24}}],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [2, 1, 0]}},
    {{"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}},
    {{"bufferView": 2, "componentType": 5121, "count": 4, "type": "VEC4"}},
    {{"bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC4"}},
    {{"bufferView": 4, "componentType": 5126, "count": 3, "type": "MAT4"}},
    {{"bufferView": 5, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]}},
    {{"bufferView": 6, "componentType": 5126, "count": 2, "type": "VEC4"}},
    {{"bufferView": 7, "componentType": 5126, "count": 6, "type": "VEC3"}},
    {{"bufferView": 8, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [0.5]}},
    {{"bufferView": 9, "componentType": 5126, "count": 2, "type": "VEC3"}}]{}
}})",
                       buffer.size(), base64(buffer), p, i, j, w, m, t, r, c, st, sv, animations);
  }
};

}  // namespace skinpose::test
