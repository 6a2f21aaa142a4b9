#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <stb_image_write.h>

#include "atomic_file.h"
#include "image.h"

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

} // namespace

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
    write_atomically(path, [&](const std::filesystem::path& tmp) {
        if (!stbi_write_png(tmp.c_str(), width, height, channels, bytes.data(), width * channels)) {
            throw std::runtime_error(path.string() + ": cannot write PNG");
        }
    });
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
    write_atomically(path, [&](const std::filesystem::path& tmp) {
        if (!stbi_write_png(tmp.c_str(), image.width, image.height, 3, bytes.data(),
                            image.width * 3)) {
            throw std::runtime_error(path.string() + ": cannot write PNG");
        }
    });
}

} // namespace ssao
