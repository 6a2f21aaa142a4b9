#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <stb_image_write.h>
#include <zlib.h>

#include "common/atomic_file.h"
#include "common/image.h"

namespace ssao {

namespace {

std::uint8_t srgb_byte(float linear) {
    if (!(linear > 0.0f)) {
        return 0;
    }
    const float c = std::min(linear, 1.0f);
    const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return static_cast<std::uint8_t>(std::lround(255.0f * s));
}

// A PNG chunk: big-endian length, type, data, CRC-32 of type and data.
std::string png_chunk(const std::string& type, const std::string& data) {
    std::string chunk(4, '\0');
    const auto n = static_cast<std::uint32_t>(data.size());
    for (int b = 0; b < 4; ++b) {
        chunk[static_cast<std::size_t>(b)] = static_cast<char>((n >> (24 - 8 * b)) & 0xff);
    }
    chunk += type + data;
    const auto crc = static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(chunk.data() + 4), static_cast<uInt>(n + 4)));
    for (int b = 0; b < 4; ++b) {
        chunk += static_cast<char>((crc >> (24 - 8 * b)) & 0xff);
    }
    return chunk;
}

} // namespace

// Encodes with stb, adds the tEXt "Description" chunk after IHDR (the 8-byte
// signature and the 25-byte IHDR chunk come first), and writes through a
// checked atomic write: a failed encode or a short write (a full disk)
// throws and leaves no file behind.
void write_png_bytes(const std::filesystem::path& path, int width, int height, int channels,
                     const std::vector<std::uint8_t>& pixels, const std::string& description) {
    std::string bytes;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
    };
    if (!stbi_write_png_to_func(append, &bytes, width, height, channels, pixels.data(),
                                width * channels) ||
        bytes.size() < 33) {
        throw std::runtime_error(path.string() + ": cannot encode PNG");
    }
    if (!description.empty()) {
        bytes.insert(33, png_chunk("tEXt", std::string("Description") + '\0' + description));
    }
    write_text_atomically(path, bytes);
}

void write_png_grey(const std::filesystem::path& path, const std::vector<float>& linear, int width,
                    int height, const std::vector<float>* coverage) {
    const int channels = coverage ? 2 : 1;
    std::vector<std::uint8_t> bytes(linear.size() * channels);
    for (std::size_t i = 0; i < linear.size(); ++i) {
        bytes[i * channels] = srgb_byte(linear[i]);
        if (coverage) {
            bytes[i * channels + 1] = (*coverage)[i] > 0 ? 255 : 0;
        }
    }
    write_png_bytes(
        path, width, height, channels, bytes,
        std::string("ssaobench preview: linear values in [0, 1] stored with the sRGB "
                    "transfer curve, so they look lighter than the data (0.5 is stored as "
                    "188 of 255 and shows as 74% grey)") +
            (coverage ? "; transparent where no surface is hit" : "") +
            ". The EXR beside it holds the linear data.");
}

void write_png_rgb_reinhard(const std::filesystem::path& path, const ImageChannels& image,
                            const std::string& name) {
    const std::vector<float>* rgb[3] = {&image.channel(name + ".R"), &image.channel(name + ".G"),
                                        &image.channel(name + ".B")};
    std::vector<std::uint8_t> bytes(image.pixel_count() * 3);
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const float v = (*rgb[c])[i];
            bytes[3 * i + static_cast<std::size_t>(c)] = srgb_byte(v > 0 ? v / (1.0f + v) : 0.0f);
        }
    }
    write_png_bytes(
        path, image.width, image.height, 3, bytes,
        "ssaobench preview of the HDR image " + name +
            ": Reinhard tone mapping c / (1 + c), stored with the sRGB transfer curve. The "
            "EXR beside it holds the linear data.");
}

} // namespace ssao
