#include "gltf_images.hpp"

#include <algorithm>
#include <exception>

#include <tiny_gltf.h>

#include <rasterpipe/image/png_reader.hpp>
#include <rasterpipe/image/srgb.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>

namespace rasterpipe::gltf {

DecodedImage decodeImageBytes(const unsigned char* bytes, std::size_t size) {
    if (isPngSignature(bytes, size)) return decodePngBytes(bytes, size);
    return oiioModule("to decode the scene's images that are not PNGs").decodeImageBytes(bytes, size);
}

TextureLevel textureLevelFrom(const DecodedImage& image, bool srgb) {
    TextureLevel level;
    level.width = image.width;
    level.height = image.height;
    level.texels.resize(static_cast<std::size_t>(image.width) * image.height);
    auto decode = [srgb](float v) { return srgb ? static_cast<float>(decodeSrgb(v)) : v; };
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

void ImageDecoder::decode(int imageIndex, const std::string& name, const unsigned char* bytes, std::size_t size) {
    if (moduleUnavailable_) return;
    try {
        decoded_[imageIndex] = decodeImageBytes(bytes, size);
        names_[imageIndex] = name;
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
