// Decoding glTF images (§3.8.3) from tinygltf's image-loading hook: PNGs through libpng,
// other formats through OpenImageIO in the OpenImageIO module (oiio/oiio_module.hpp), which is
// loaded only when a scene has such an image.
//
// Implements: the hook (bytes of an embedded data URI, an external file or a buffer view →
// linear-light RGBA float, sRGB-decoded with the exact transfer function), the mip chain
// (2×2 box filter in linear light, down to 1×1; an odd size drops its last row or column,
// as glGenerateMipmap may), and the bookkeeping of images that could not be decoded so that
// materials fall back as docs/scene-format.md says (warning; the texture counts as absent);
// the texture limits (docs/reliability.md, "Limits"): at most kMaxTextureDimension texels a
// side, and the memory a texture takes charged to the budget, both checked from the PNG or
// JPEG header before anything is decoded (after decoding for other formats).
// Does not implement: KHR_texture_basisu, EXT_texture_webp (their images are reported and
// ignored), 16-bit precision beyond float.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <rasterpipe/image/decoded_image.hpp>
#include <rasterpipe/io/input_policy.hpp>
#include <rasterpipe/scene/texture.hpp>

namespace tinygltf {
class Model;
class TinyGLTF;
struct Image;
}

namespace rasterpipe::gltf {

// A texture wider or taller than this is refused (GL_MAX_TEXTURE_SIZE of common GPUs).
inline constexpr int kMaxTextureDimension = 16384;

// The size a PNG (IHDR) or baseline/progressive JPEG (SOFn) header declares; false for
// other formats and for headers too short or malformed to say.
bool imageDimensionsFromHeader(const unsigned char* bytes, std::size_t size, int& width, int& height);

// The bytes a decoded texture keeps: RGBA float texels of level 0 and its mip chain (at most
// 4/3 of level 0).
std::uint64_t textureBytes(int width, int height);

class ImageDecoder {
public:
    ImageDecoder(std::string file, const InputPolicy& input) : file_(std::move(file)), input_(input) {}

    // Installs the hook on `loader`; this object must outlive the load.
    void install(tinygltf::TinyGLTF& loader);

    // After loading: decodes images stored in buffer views (checked against their buffers
    // here, because tinygltf does not check them) and notes every image that failed. Throws
    // OiioModuleUnavailable when the module that decodes images cannot be loaded.
    void finish(const tinygltf::Model& model);

    // The decoded texture of images[index], or null with the reason in failure(). `srgb`:
    // colour data, sRGB-decoded (base colour and emissive textures, §3.9.2, §3.9.3); otherwise
    // the values as stored (metallic-roughness, normal and occlusion textures are linear). Each
    // encoding is built once, on first use.
    std::shared_ptr<const Texture> texture(int index, bool srgb = true) const;
    std::string failure(int index) const;

private:
    static bool hook(tinygltf::Image* image, int imageIndex, std::string* error, std::string* warning, int requestedWidth,
                     int requestedHeight, const unsigned char* bytes, int size, void* self);
    void decode(int imageIndex, const std::string& name, const unsigned char* bytes, std::size_t size);

    // Throws InputError when a width × height texture breaks a limit.
    void checkTextureSize(int imageIndex, int width, int height) const;

    std::string file_;
    const InputPolicy& input_;
    std::map<int, DecodedImage> decoded_;
    std::map<int, std::string> names_;
    mutable std::map<std::pair<int, bool>, std::shared_ptr<const Texture>> textures_;
    std::map<int, std::string> failures_;
    std::exception_ptr moduleUnavailable_;  // rethrown by finish()
    std::exception_ptr overLimit_;          // rethrown by finish(): a limit refuses the whole file
};

// Decodes an image's bytes: a PNG through libpng (image/png_reader.hpp), any other format
// through OpenImageIO in the OpenImageIO module, loaded only then. Throws std::runtime_error
// for bytes that cannot be decoded, OiioModuleUnavailable when the module is needed and missing.
DecodedImage decodeImageBytes(const unsigned char* bytes, std::size_t size);

// A texture's level 0 from decoded channel values, sRGB-decoded (exact transfer function)
// when `srgb`; grey becomes RGB, a missing alpha 1.
TextureLevel textureLevelFrom(const DecodedImage& image, bool srgb);

// Appends levels 1 … n to `texture` from its level 0 (box filter in linear light).
void buildMipChain(Texture& texture);

}  // namespace rasterpipe::gltf
