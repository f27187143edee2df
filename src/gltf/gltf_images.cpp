#include "gltf_images.hpp"

#include <algorithm>
#include <exception>

#include <tiny_gltf.h>

#include <rasterpipe/image/srgb_tables.hpp>
#include <rasterpipe/image/png_reader.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/image/srgb.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>

namespace rasterpipe::gltf {

namespace {

std::uint32_t bigEndian32(const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 | static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}

}  // namespace

bool imageDimensionsFromHeader(const unsigned char* bytes, std::size_t size, int& width, int& height) {
    // PNG (ISO/IEC 15948 §5.2, §11.2.2): the signature, then IHDR with width and height.
    if (isPngSignature(bytes, size)) {
        if (size < 24 || std::string(reinterpret_cast<const char*>(bytes + 12), 4) != "IHDR") return false;
        std::uint32_t w = bigEndian32(bytes + 16), h = bigEndian32(bytes + 20);
        width = static_cast<int>(std::min<std::uint32_t>(w, 1u << 30));
        height = static_cast<int>(std::min<std::uint32_t>(h, 1u << 30));
        return true;
    }
    // JPEG (ITU T.81 §B.1.1): SOI, then marker segments up to a start of frame (SOF0–SOF15
    // but DHT C4, JPG C8 and DAC CC), whose payload is precision, height, width.
    if (size < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) return false;
    std::size_t i = 2;
    while (i + 4 <= size) {
        if (bytes[i] != 0xFF) return false;
        const unsigned char marker = bytes[i + 1];
        if (marker == 0xFF) {  // fill byte
            ++i;
            continue;
        }
        const std::size_t length = static_cast<std::size_t>(bytes[i + 2]) << 8 | bytes[i + 3];
        if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
            if (i + 9 > size) return false;
            height = static_cast<int>(bytes[i + 5]) << 8 | bytes[i + 6];
            width = static_cast<int>(bytes[i + 7]) << 8 | bytes[i + 8];
            return true;
        }
        if (length < 2) return false;
        i += 2 + length;
    }
    return false;
}

std::uint64_t textureBytes(int width, int height) {
    std::uint64_t level0 = multiplyBytes(multiplyBytes(static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height)), sizeof(Vec4f));
    return addBytes(level0, level0 / 3);
}

DecodedImage decodeImageBytes(const unsigned char* bytes, std::size_t size) {
    if (isPngSignature(bytes, size)) return decodePngBytes(bytes, size);
    return oiioModule("to decode the scene's images that are not PNGs").decodeImageBytes(bytes, size);
}

TextureLevel textureLevelFrom(const DecodedImage& image, bool srgb) {
    TextureLevel level;
    level.width = image.width;
    level.height = image.height;
    level.texels.resize(static_cast<std::size_t>(image.width) * image.height);
    auto decode = [srgb](float v) { return srgb ? decodeSrgbTexel(v) : v; };  // = float(decodeSrgb(v))
    const int channels = image.channels;
    for (std::size_t i = 0; i < level.texels.size(); ++i) {
        const float* p = &image.values[i * channels];
        Vec4f t;
        switch (channels) {
            case 1: t = {decode(p[0]), decode(p[0]), decode(p[0]), 1}; break;  // grey
            case 2: t = {decode(p[0]), decode(p[0]), decode(p[0]), p[1]}; break;  // grey + alpha
            case 3: t = {decode(p[0]), decode(p[1]), decode(p[2]), 1}; break;
            default: t = {decode(p[0]), decode(p[1]), decode(p[2]), p[3]}; break;
        }
        level.texels[i] = t;
    }
    return level;
}

void buildMipChain(Texture& texture) {
    while (!texture.levels.empty()) {
        const TextureLevel& source = texture.levels.back();
        if (source.width == 1 && source.height == 1) break;
        TextureLevel next;
        next.width = std::max(1, source.width / 2);
        next.height = std::max(1, source.height / 2);
        next.texels.resize(static_cast<std::size_t>(next.width) * next.height);
        for (int j = 0; j < next.height; ++j) {
            for (int i = 0; i < next.width; ++i) {
                Vec4f sum{0, 0, 0, 0};
                int n = 0;
                for (int dj = 0; dj < 2; ++dj) {
                    for (int di = 0; di < 2; ++di) {
                        int x = std::min(2 * i + di, source.width - 1);
                        int y = std::min(2 * j + dj, source.height - 1);
                        sum = sum + source.texels[static_cast<std::size_t>(y) * source.width + x];
                        ++n;
                    }
                }
                next.texels[static_cast<std::size_t>(j) * next.width + i] = sum / static_cast<float>(n);
            }
        }
        texture.levels.push_back(std::move(next));
    }
}

void ImageDecoder::install(tinygltf::TinyGLTF& loader) { loader.SetImageLoader(&ImageDecoder::hook, this); }

bool ImageDecoder::hook(tinygltf::Image* image, int imageIndex, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void* self) {
    auto* decoder = static_cast<ImageDecoder*>(self);
    // Buffer-view images are decoded in finish(), after their view is checked: tinygltf hands
    // over a pointer it computed without checking the view against its buffer.
    if (image->bufferView >= 0) return true;
    if (!bytes || size <= 0) {
        decoder->failures_[imageIndex] = "the image data is empty";
        return true;
    }
    decoder->decode(imageIndex, image->name, bytes, static_cast<std::size_t>(size));
    // Always true: a texture that cannot be decoded is a warning, not a failed load.
    return true;
}

void ImageDecoder::checkTextureSize(int imageIndex, int width, int height) const {
    const std::string place = "images[" + std::to_string(imageIndex) + "]";
    if (width > kMaxTextureDimension || height > kMaxTextureDimension) {
        throw InputError(file_, place, "the image is " + std::to_string(width) + " × " + std::to_string(height) +
                                           " texels; textures may be at most " + std::to_string(kMaxTextureDimension) +
                                           " a side (a fixed limit, docs/reliability.md, \"Limits\")");
    }
    // Kept: the texture and its mip chain; for a moment besides: the decoded channels (at most
    // four floats a texel).
    const std::uint64_t kept = textureBytes(width, height);
    const std::uint64_t decoding = multiplyBytes(multiplyBytes(static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height)), 4 * sizeof(float));
    input_.requireMemory(addBytes(kept, decoding), "decoding " + std::to_string(width) + " × " + std::to_string(height) + " texels", file_, place);
    input_.chargeMemory(kept, "the texture", file_, place);
}

void ImageDecoder::decode(int imageIndex, const std::string& name, const unsigned char* bytes, std::size_t size) {
    if (moduleUnavailable_ || overLimit_) return;
    try {
        int width = 0, height = 0;
        bool sized = imageDimensionsFromHeader(bytes, size, width, height);
        if (sized) checkTextureSize(imageIndex, width, height);
        DecodedImage decoded = decodeImageBytes(bytes, size);
        if (!sized) checkTextureSize(imageIndex, decoded.width, decoded.height);
        // Kept decoded: the sRGB and the linear texture are built when first asked for.
        decoded_[imageIndex] = std::move(decoded);
        names_[imageIndex] = name;
    } catch (const InputError&) {
        // A limit: the whole file is refused, after tinygltf has returned.
        overLimit_ = std::current_exception();
    } catch (const OiioModuleUnavailable&) {
        // Not a fault of this image, and not a warning: rasterpipe is installed incompletely.
        // Kept until finish(), so that it does not unwind through tinygltf's frames.
        moduleUnavailable_ = std::current_exception();
    } catch (const std::exception& error) {
        failures_[imageIndex] = error.what();
    }
}

void ImageDecoder::finish(const tinygltf::Model& model) {
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        const int index = static_cast<int>(i);
        if (decoded_.count(index) || failures_.count(index)) continue;
        const tinygltf::Image& image = model.images[i];
        if (image.bufferView >= 0) {
            // Checked here; an image view that leaves its buffer is an error of the file.
            if (static_cast<std::size_t>(image.bufferView) >= model.bufferViews.size()) {
                failures_[index] = "bufferView " + std::to_string(image.bufferView) + " does not exist";
                continue;
            }
            const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(image.bufferView)];
            if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
                failures_[index] = "its buffer view names a buffer that does not exist";
                continue;
            }
            const auto& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
            if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset || view.byteLength == 0) {
                failures_[index] = "its buffer view lies outside its buffer";
                continue;
            }
            decode(index, image.name, data.data() + view.byteOffset, view.byteLength);
        } else if (!image.uri.empty()) {
            failures_[index] = "cannot read the image file '" + image.uri + "'";
        } else {
            failures_[index] = "the image has no data";
        }
    }
    if (overLimit_) std::rethrow_exception(overLimit_);
    if (moduleUnavailable_) std::rethrow_exception(moduleUnavailable_);
}

std::shared_ptr<const Texture> ImageDecoder::texture(int index, bool srgb) const {
    auto cached = textures_.find({index, srgb});
    if (cached != textures_.end()) return cached->second;
    auto image = decoded_.find(index);
    if (image == decoded_.end()) return nullptr;
    auto texture = std::make_shared<Texture>();
    auto name = names_.find(index);
    if (name != names_.end()) texture->name = name->second;
    texture->levels.push_back(textureLevelFrom(image->second, srgb));
    buildMipChain(*texture);
    textures_[{index, srgb}] = texture;
    return texture;
}

std::string ImageDecoder::failure(int index) const {
    auto it = failures_.find(index);
    return it == failures_.end() ? std::string("the image does not exist") : it->second;
}

}  // namespace rasterpipe::gltf
