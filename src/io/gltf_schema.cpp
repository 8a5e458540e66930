// glTF 2.0 schema types (see gltf_schema.h). The tables below transcribe the property types of
// the specification's JSON schema (glTF 2.0, section 5, "Properties Reference"), object by
// object. Every object may also carry `name` (a string), `extensions` (an object) and `extras`
// (anything); properties the tables do not name are allowed and left unchecked, as the schema's
// additionalProperties allows for extensions' own data.
#include "io/gltf_schema.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>

namespace candela::io {
namespace {

using nlohmann::json;

// Uint: an index or enum, which tinygltf stores in an int (0 .. INT_MAX); Size: a byte count,
// offset or element count, which it stores in a size_t (0 .. 2^53, where doubles are exact).
enum class Base : uint8_t { Any, Uint, Size, Number, Bool, String, Object, Array };

struct Prop;
struct Type {
  Base base = Base::Any;
  std::span<const Prop> props{};  // Object: the properties we know
  const Type* elem = nullptr;     // Array: element type; Object without props: every value's type
  int size = -1;                  // Array: exact length (-1: any, 0: at least one element)
};
struct Prop {
  std::string_view name;
  const Type* type;
  bool required = false;
};

constexpr Type kUint{Base::Uint};
constexpr Type kSize{Base::Size};
constexpr Type kNumber{Base::Number};
constexpr Type kBool{Base::Bool};
constexpr Type kString{Base::String};
constexpr Type kObject{Base::Object};
constexpr Type kUints{Base::Array, {}, &kUint, 0};
constexpr Type kNumbers{Base::Array, {}, &kNumber};
constexpr Type kNonEmptyNumbers{Base::Array, {}, &kNumber, 0};
constexpr Type kStrings{Base::Array, {}, &kString, 0};
constexpr Type kVec2{Base::Array, {}, &kNumber, 2};
constexpr Type kVec3{Base::Array, {}, &kNumber, 3};
constexpr Type kVec4{Base::Array, {}, &kNumber, 4};
constexpr Type kMat4{Base::Array, {}, &kNumber, 16};
constexpr Type kUintMap{Base::Object, {}, &kUint};  // attribute name -> accessor index
constexpr Type kObjects{Base::Array, {}, &kObject};

// Textures (textureInfo, normalTextureInfo, occlusionTextureInfo) and KHR_texture_transform.
constexpr Prop kTransformProps[] = {
    {"offset", &kVec2}, {"rotation", &kNumber}, {"scale", &kVec2}, {"texCoord", &kUint}};
constexpr Type kTransform{Base::Object, kTransformProps};
constexpr Prop kTextureExtProps[] = {{"KHR_texture_transform", &kTransform}};
constexpr Type kTextureExt{Base::Object, kTextureExtProps};
constexpr Prop kTextureInfoProps[] = {{"index", &kUint, true},
                                      {"texCoord", &kUint},
                                      {"scale", &kNumber},
                                      {"strength", &kNumber},
                                      {"extensions", &kTextureExt}};
constexpr Type kTextureInfo{Base::Object, kTextureInfoProps};

// Materials and the material extensions we read.
constexpr Prop kPbrProps[] = {{"baseColorFactor", &kVec4},
                              {"baseColorTexture", &kTextureInfo},
                              {"metallicFactor", &kNumber},
                              {"roughnessFactor", &kNumber},
                              {"metallicRoughnessTexture", &kTextureInfo}};
constexpr Type kPbr{Base::Object, kPbrProps};
constexpr Prop kTransmissionProps[] = {{"transmissionFactor", &kNumber},
                                       {"transmissionTexture", &kTextureInfo}};
constexpr Type kTransmission{Base::Object, kTransmissionProps};
constexpr Prop kIorProps[] = {{"ior", &kNumber}};
constexpr Type kIor{Base::Object, kIorProps};
constexpr Prop kMaterialExtProps[] = {{"KHR_materials_transmission", &kTransmission},
                                      {"KHR_materials_ior", &kIor}};
constexpr Type kMaterialExt{Base::Object, kMaterialExtProps};
constexpr Prop kMaterialProps[] = {
    {"pbrMetallicRoughness", &kPbr},     {"normalTexture", &kTextureInfo},
    {"occlusionTexture", &kTextureInfo}, {"emissiveTexture", &kTextureInfo},
    {"emissiveFactor", &kVec3},          {"alphaMode", &kString},
    {"alphaCutoff", &kNumber},           {"doubleSided", &kBool},
    {"extensions", &kMaterialExt}};
constexpr Type kMaterial{Base::Object, kMaterialProps};

// Geometry: buffers, views, accessors, meshes.
constexpr Prop kBufferProps[] = {{"uri", &kString}, {"byteLength", &kSize, true}};
constexpr Type kBuffer{Base::Object, kBufferProps};
constexpr Prop kViewProps[] = {{"buffer", &kUint, true},
                               {"byteOffset", &kSize},
                               {"byteLength", &kSize, true},
                               {"byteStride", &kSize},
                               {"target", &kUint}};
constexpr Type kView{Base::Object, kViewProps};
constexpr Prop kSparsePartProps[] = {
    {"bufferView", &kUint, true}, {"byteOffset", &kUint}, {"componentType", &kUint}};
constexpr Type kSparsePart{Base::Object, kSparsePartProps};
constexpr Prop kSparseProps[] = {
    {"count", &kUint, true}, {"indices", &kSparsePart, true}, {"values", &kSparsePart, true}};
constexpr Type kSparse{Base::Object, kSparseProps};
constexpr Prop kAccessorProps[] = {
    {"bufferView", &kUint},     {"byteOffset", &kSize},     {"componentType", &kUint, true},
    {"normalized", &kBool},     {"count", &kSize, true},    {"type", &kString, true},
    {"max", &kNonEmptyNumbers}, {"min", &kNonEmptyNumbers}, {"sparse", &kSparse}};
constexpr Type kAccessor{Base::Object, kAccessorProps};
constexpr Type kTargets{Base::Array, {}, &kUintMap, 0};
constexpr Prop kPrimitiveProps[] = {{"attributes", &kUintMap, true},
                                    {"indices", &kUint},
                                    {"material", &kUint},
                                    {"mode", &kUint},
                                    {"targets", &kTargets}};
constexpr Type kPrimitive{Base::Object, kPrimitiveProps};
constexpr Type kPrimitives{Base::Array, {}, &kPrimitive, 0};
constexpr Prop kMeshProps[] = {{"primitives", &kPrimitives, true}, {"weights", &kNumbers}};
constexpr Type kMesh{Base::Object, kMeshProps};

// Scene graph, cameras and KHR_lights_punctual.
constexpr Prop kNodeLightProps[] = {{"light", &kUint, true}};
constexpr Type kNodeLight{Base::Object, kNodeLightProps};
constexpr Prop kNodeExtProps[] = {{"KHR_lights_punctual", &kNodeLight}};
constexpr Type kNodeExt{Base::Object, kNodeExtProps};
constexpr Prop kNodeProps[] = {
    {"camera", &kUint},     {"children", &kUints},    {"skin", &kUint},  {"matrix", &kMat4},
    {"mesh", &kUint},       {"rotation", &kVec4},     {"scale", &kVec3}, {"translation", &kVec3},
    {"weights", &kNumbers}, {"extensions", &kNodeExt}};
constexpr Type kNode{Base::Object, kNodeProps};
constexpr Prop kSceneProps[] = {{"nodes", &kUints}};
constexpr Type kScene{Base::Object, kSceneProps};
constexpr Prop kPerspectiveProps[] = {{"aspectRatio", &kNumber},
                                      {"yfov", &kNumber, true},
                                      {"zfar", &kNumber},
                                      {"znear", &kNumber, true}};
constexpr Type kPerspective{Base::Object, kPerspectiveProps};
constexpr Prop kOrthographicProps[] = {{"xmag", &kNumber, true},
                                       {"ymag", &kNumber, true},
                                       {"zfar", &kNumber, true},
                                       {"znear", &kNumber, true}};
constexpr Type kOrthographic{Base::Object, kOrthographicProps};
constexpr Prop kCameraProps[] = {
    {"type", &kString, true}, {"perspective", &kPerspective}, {"orthographic", &kOrthographic}};
constexpr Type kCamera{Base::Object, kCameraProps};
constexpr Prop kSpotProps[] = {{"innerConeAngle", &kNumber}, {"outerConeAngle", &kNumber}};
constexpr Type kSpot{Base::Object, kSpotProps};
constexpr Prop kLightProps[] = {{"type", &kString, true},
                                {"color", &kVec3},
                                {"intensity", &kNumber},
                                {"range", &kNumber},
                                {"spot", &kSpot}};
constexpr Type kLight{Base::Object, kLightProps};
constexpr Type kLights{Base::Array, {}, &kLight};
constexpr Prop kPunctualProps[] = {{"lights", &kLights}};
constexpr Type kPunctual{Base::Object, kPunctualProps};
constexpr Prop kRootExtProps[] = {{"KHR_lights_punctual", &kPunctual}};
constexpr Type kRootExt{Base::Object, kRootExtProps};

// Images and the rest.
constexpr Prop kTextureProps[] = {{"sampler", &kUint}, {"source", &kUint}};
constexpr Type kTexture{Base::Object, kTextureProps};
constexpr Prop kImageProps[] = {{"uri", &kString}, {"mimeType", &kString}, {"bufferView", &kUint}};
constexpr Type kImage{Base::Object, kImageProps};
constexpr Prop kSamplerProps[] = {
    {"magFilter", &kUint}, {"minFilter", &kUint}, {"wrapS", &kUint}, {"wrapT", &kUint}};
constexpr Type kSampler{Base::Object, kSamplerProps};
constexpr Prop kSkinProps[] = {
    {"inverseBindMatrices", &kUint}, {"skeleton", &kUint}, {"joints", &kUints, true}};
constexpr Type kSkin{Base::Object, kSkinProps};
constexpr Prop kAnimationProps[] = {{"channels", &kObjects, true}, {"samplers", &kObjects, true}};
constexpr Type kAnimation{Base::Object, kAnimationProps};
constexpr Prop kAssetProps[] = {{"version", &kString, true},
                                {"minVersion", &kString},
                                {"generator", &kString},
                                {"copyright", &kString}};
constexpr Type kAsset{Base::Object, kAssetProps};

constexpr Type array_of(const Type* t) {
  return Type{Base::Array, {}, t, 0};
}
constexpr Type kScenes = array_of(&kScene), kNodes = array_of(&kNode), kMeshes = array_of(&kMesh),
               kAccessors = array_of(&kAccessor), kViews = array_of(&kView),
               kBuffers = array_of(&kBuffer), kMaterials = array_of(&kMaterial),
               kTextures = array_of(&kTexture), kImages = array_of(&kImage),
               kSamplers = array_of(&kSampler), kCameras = array_of(&kCamera),
               kSkins = array_of(&kSkin), kAnimations = array_of(&kAnimation);
constexpr Prop kRootProps[] = {{"asset", &kAsset, true},
                               {"scene", &kUint},
                               {"scenes", &kScenes},
                               {"nodes", &kNodes},
                               {"meshes", &kMeshes},
                               {"accessors", &kAccessors},
                               {"bufferViews", &kViews},
                               {"buffers", &kBuffers},
                               {"materials", &kMaterials},
                               {"textures", &kTextures},
                               {"images", &kImages},
                               {"samplers", &kSamplers},
                               {"cameras", &kCameras},
                               {"skins", &kSkins},
                               {"animations", &kAnimations},
                               {"extensionsUsed", &kStrings},
                               {"extensionsRequired", &kStrings},
                               {"extensions", &kRootExt}};
constexpr Type kRoot{Base::Object, kRootProps};

std::string kind_of(const json& v) {
  switch (v.type()) {
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return "the string " + v.dump();
    case json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case json::value_t::null:
      return "null";
    default:
      return v.dump();  // numbers, shown as written
  }
}

const char* expected(Base b) {
  switch (b) {
    case Base::Uint:
    case Base::Size:
      return "an integer >= 0";
    case Base::Number:
      return "a number";
    case Base::Bool:
      return "true or false";
    case Base::String:
      return "a string";
    case Base::Object:
      return "an object";
    case Base::Array:
      return "an array";
    default:
      return "a value";
  }
}

bool has_base(const json& v, Base b) {
  switch (b) {
    case Base::Any:
      return true;
    case Base::Uint:
    case Base::Size: {
      // Compared as doubles before any conversion: 1e300 must not be cast to an integer (UB).
      if (!v.is_number() || (v.is_number_integer() && !v.is_number_unsigned())) return false;
      const double d = v.is_number_unsigned() ? double(v.get<uint64_t>()) : v.get<double>();
      const double max = b == Base::Uint ? double(INT_MAX) : 9007199254740992.0;  // 2^53
      return d >= 0 && d <= max && d == std::floor(d);
    }
    case Base::Number:
      return v.is_number();
    case Base::Bool:
      return v.is_boolean();
    case Base::String:
      return v.is_string();
    case Base::Object:
      return v.is_object();
    case Base::Array:
      return v.is_array();
  }
  return false;
}

std::optional<std::string> check(const json& v, const Type& t, const std::string& path) {
  if (!has_base(v, t.base)) {
    const bool too_large =
        (t.base == Base::Uint || t.base == Base::Size) && v.is_number() &&
        v.get<double>() > (t.base == Base::Uint ? double(INT_MAX) : 9007199254740992.0);
    return path + ": expected " + expected(t.base) + ", got " + kind_of(v) +
           (too_large ? (t.base == Base::Uint ? " (at most 2147483647)" : " (at most 2^53)") : "");
  }
  if (t.base == Base::Array) {
    if (t.size > 0 && v.size() != size_t(t.size))
      return path + ": expected " + std::to_string(t.size) + " elements, got " +
             std::to_string(v.size());
    if (t.size == 0 && v.empty()) return path + ": expected at least one element, got none";
    for (size_t i = 0; i < v.size() && t.elem; ++i)
      if (auto e = check(v[i], *t.elem, path + "[" + std::to_string(i) + "]")) return e;
    return std::nullopt;
  }
  if (t.base != Base::Object) return std::nullopt;
  for (const Prop& p : t.props)
    if (p.required && !v.contains(p.name))
      return path + ": missing the required property \"" + std::string(p.name) + "\"";
  for (const auto& [key, value] : v.items()) {
    const std::string sub = path.empty() ? key : path + "." + key;
    const Type* kt = t.elem;
    for (const Prop& p : t.props)
      if (p.name == key) kt = p.type;
    if (!kt && key == "name") kt = &kString;
    if (!kt && key == "extensions") kt = &kObject;
    if (kt)
      if (auto e = check(value, *kt, sub)) return e;
  }
  return std::nullopt;
}

// A count the types above have already checked (an integer in 0 .. 2^53), or `otherwise`.
uint64_t count(const json& object, const char* key, uint64_t otherwise = 0) {
  const auto it = object.find(key);
  return it == object.end() ? otherwise : uint64_t(it->get<double>());
}

// The byte ranges the specification bounds (section 3.6.1.1): a buffer and a buffer view hold
// at least one byte, and a view lies inside its buffer. tinygltf reads an image from
// `&buffer.data[byteOffset]` for `byteLength` bytes without checking either.
std::optional<std::string> check_views(const json& document) {
  const auto buffers = document.find("buffers");
  const size_t nbuffers = buffers == document.end() ? 0 : buffers->size();
  for (size_t i = 0; i < nbuffers; ++i)
    if (count((*buffers)[i], "byteLength") < 1)
      return "buffers[" + std::to_string(i) + "].byteLength: expected at least 1, got 0";
  const auto views = document.find("bufferViews");
  if (views == document.end()) return std::nullopt;
  for (size_t i = 0; i < views->size(); ++i) {
    const json& v = (*views)[i];
    const std::string at = "bufferViews[" + std::to_string(i) + "]";
    const uint64_t b = count(v, "buffer"), offset = count(v, "byteOffset"),
                   length = count(v, "byteLength");
    if (b >= nbuffers)
      return at + ".buffer: " + std::to_string(b) + " names no buffer (the file has " +
             std::to_string(nbuffers) + ")";
    if (length < 1) return at + ".byteLength: expected at least 1, got 0";
    const uint64_t size = count((*buffers)[b], "byteLength");
    if (offset > size || length > size - offset)
      return at + ": bytes " + std::to_string(offset) + " .. " + std::to_string(offset + length) +
             " run past the end of buffers[" + std::to_string(b) + "] (byteLength " +
             std::to_string(size) + ")";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> check_gltf_schema(const json& document) {
  if (!document.is_object()) return std::string("the glTF JSON is not an object");
  if (auto e = check(document, kRoot, "")) return "schema: " + *e;
  return check_views(document);
}

}  // namespace candela::io
