// Image files for the metrics: PNG, BMP, TGA (and the other formats stb_image
// decodes) as the FLIP tool loads them, the project's EXR reader, and PNG
// pictures through the project's PNG writer.
#include "bench/metrics/image_io.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <memory>

#include <stb_image.h>

#include "common/atomic_file.h"
#include "common/error.h"

namespace ssao::metrics {

namespace {

// Interleaved values in [0, 1] (8 and 16 bits; "srgb") or as stored (Radiance
// HDR; "linear"), decoded by stb_image with the file's own channel count.
struct Decoded {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> values;
    bool integer = true;
};

template <typename T> using StbPixels = std::unique_ptr<T, void (*)(void*)>;

template <typename T>
void widen(const T* raw, std::size_t count, int shift, std::vector<float>& values) {
    values.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        values[i] = static_cast<float>(raw[i] >> shift) / 255.0f;
    }
}

// The file is read once; stb_image decodes it from memory.
Decoded decode(const std::filesystem::path& path) {
    const std::string file = read_file_text(path);
    const auto* bytes = reinterpret_cast<const stbi_uc*>(file.data());
    const int size = static_cast<int>(std::min<std::size_t>(file.size(), INT_MAX));
    const auto unreadable = [&] {
        return InputError(path.string() + ": not a readable image (" + stbi_failure_reason() + ")");
    };
    Decoded d;
    int& w = d.width;
    int& h = d.height;
    int& nc = d.channels;
    const auto count = [&] { return static_cast<std::size_t>(w) * h * nc; };
    if (stbi_is_hdr_from_memory(bytes, size)) {
        d.integer = false;
        StbPixels<float> raw(stbi_loadf_from_memory(bytes, size, &w, &h, &nc, 0), stbi_image_free);
        if (!raw) {
            throw unreadable();
        }
        d.values.assign(raw.get(), raw.get() + count());
    } else if (stbi_is_16_bit_from_memory(bytes, size)) { // the high byte, then / 255 (flip.md 1)
        StbPixels<stbi_us> raw(stbi_load_16_from_memory(bytes, size, &w, &h, &nc, 0),
                               stbi_image_free);
        if (!raw) {
            throw unreadable();
        }
        widen(raw.get(), count(), 8, d.values);
    } else {
        StbPixels<stbi_uc> raw(stbi_load_from_memory(bytes, size, &w, &h, &nc, 0), stbi_image_free);
        if (!raw) {
            throw unreadable();
        }
        widen(raw.get(), count(), 0, d.values);
    }
    return d;
}

ImageChannels read_with_stb(const std::filesystem::path& path) {
    std::error_code ec; // a path the system cannot look up (too long) is not found either
    if (!std::filesystem::exists(path, ec)) {
        throw InputError(path.string() + ": no such file" + (ec ? " (" + ec.message() + ")" : ""));
    }
    const Decoded d = decode(path);
    if (d.width <= 0 || d.height <= 0 || d.channels <= 0) {
        throw InputError(path.string() + ": the image has no pixels");
    }
    const std::size_t n = static_cast<std::size_t>(d.width) * d.height;
    const std::size_t nc = static_cast<std::size_t>(d.channels);
    ImageChannels image(d.width, d.height);
    const bool grey = nc < 3; // grey, or grey and alpha: grey into all three
    const char* names[3] = {"R", "G", "B"};
    for (std::size_t c = 0; c < 3; ++c) {
        std::vector<float>& plane = image.add_channel(names[c]);
        const std::size_t source = grey ? 0 : c;
        for (std::size_t i = 0; i < n; ++i) {
            plane[i] = d.values[i * nc + source];
        }
    }
    image.attributes["ssaobench.file_encoding"] = d.integer ? "srgb" : "linear";
    return image;
}

} // namespace

ImageChannels read_image(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& ch : ext) {
        ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    if (ext == ".exr") {
        return read_exr(path);
    }
    return read_with_stb(path);
}

Planes rgb_planes(const ImageChannels& image, const std::filesystem::path& path) {
    Planes p;
    p.width = image.width;
    p.height = image.height;
    for (const char* name : {"R", "G", "B"}) {
        const auto it = image.channels.find(name);
        if (it == image.channels.end()) {
            throw InputError(path.string() + ": no channel '" + name + "'");
        }
        p.c.push_back(it->second);
    }
    return p;
}

void write_png_rgb8(const std::filesystem::path& path, const std::vector<std::uint8_t>& rgb,
                    int width, int height) {
    write_png_bytes(path, width, height, 3, rgb, "");
}

void write_png_grey8(const std::filesystem::path& path, const std::vector<std::uint8_t>& grey,
                     int width, int height) {
    write_png_bytes(path, width, height, 1, grey, "");
}

} // namespace ssao::metrics
