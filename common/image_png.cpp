#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <png.h>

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

// Appends what libpng writes to the string it was given.
void append_bytes(png_structp png, png_bytep data, png_size_t size) {
    static_cast<std::string*>(png_get_io_ptr(png))
        ->append(reinterpret_cast<const char*>(data), size);
}

// Encodes into `bytes`; false (and libpng's message in `error`) if libpng
// refuses. libpng reports errors by longjmp, so nothing here has a
// destructor to skip.
bool encode_png(std::string& bytes, int width, int height, int channels, const std::uint8_t* pixels,
                const char* description, char (&error)[256]) {
    png_structp png = png_create_write_struct(
        PNG_LIBPNG_VER_STRING, &error,
        [](png_structp p, png_const_charp message) {
            std::snprintf(*static_cast<char(*)[256]>(png_get_error_ptr(p)), 256, "%s", message);
            png_longjmp(p, 1);
        },
        nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        std::snprintf(error, sizeof error, "out of memory");
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    static constexpr int kColourType[5] = {0, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                           PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    png_set_write_fn(png, &bytes, append_bytes, nullptr);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 kColourType[channels], PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    // zlib level 1 with the Sub filter: a 256 x 256 preview in about 1 ms,
    // against 6 ms for stb's encoder and 15 ms for libpng's defaults, in
    // files smaller than stb's.
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_text text{};
    if (*description) {
        text.compression = PNG_TEXT_COMPRESSION_NONE;
        text.key = const_cast<char*>("Description");
        text.text = const_cast<char*>(description);
        png_set_text(png, info, &text, 1);
    }
    png_write_info(png, info);
    const std::size_t stride = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
    for (int y = 0; y < height; ++y) {
        png_write_row(png, pixels + static_cast<std::size_t>(y) * stride);
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

} // namespace

// Encodes with libpng, with the description as a tEXt "Description" chunk
// before the pixels, and writes through a checked atomic write: a failed
// encode or a short write (a full disk) throws and leaves no file behind.
void write_png_bytes(const std::filesystem::path& path, int width, int height, int channels,
                     const std::vector<std::uint8_t>& pixels, const std::string& description) {
    if (channels < 1 || channels > 4 || width < 1 || height < 1 ||
        pixels.size() != static_cast<std::size_t>(width) * height * channels) {
        throw std::runtime_error(path.string() + ": cannot encode PNG (" + std::to_string(width) +
                                 " x " + std::to_string(height) + " x " + std::to_string(channels) +
                                 " does not match " + std::to_string(pixels.size()) + " bytes)");
    }
    std::string bytes;
    char error[256] = "";
    if (!encode_png(bytes, width, height, channels, pixels.data(), description.c_str(), error)) {
        throw std::runtime_error(path.string() + ": cannot encode PNG (" + error + ")");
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
