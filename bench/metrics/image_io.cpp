// Image files for the metrics through OpenImageIO (PNG and other formats) and
// the project's EXR reader.
#include "bench/metrics/image_io.h"

#include <cctype>

#include <OpenImageIO/imageio.h>

#include "common/atomic_file.h"
#include "common/error.h"

namespace ssao::metrics {

namespace {

ImageChannels read_with_oiio(const std::filesystem::path& path) {
    std::error_code ec; // a path the system cannot look up (too long) is not found either
    if (!std::filesystem::exists(path, ec)) {
        throw InputError(path.string() + ": no such file" + (ec ? " (" + ec.message() + ")" : ""));
    }
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1); // no alpha compositing: values as stored
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) {
        throw InputError(path.string() + ": not a readable image (" + OIIO::geterror() + ")");
    }
    const OIIO::ImageSpec& spec = in->spec();
    const int w = spec.width, h = spec.height, nc = spec.nchannels;
    if (w <= 0 || h <= 0 || nc <= 0) {
        throw InputError(path.string() + ": the image has no pixels");
    }
    const std::size_t n = static_cast<std::size_t>(w) * h;
    std::vector<float> values(n * nc);
    ImageChannels image(w, h);
    const bool integer =
        spec.format == OIIO::TypeDesc::UINT8 || spec.format == OIIO::TypeDesc::UINT16;
    if (spec.format == OIIO::TypeDesc::UINT16) {
        std::vector<std::uint16_t> raw(n * nc);
        if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT16, raw.data())) {
            throw InputError(path.string() + ": cannot read its pixels (" + in->geterror() + ")");
        }
        for (std::size_t i = 0; i < raw.size(); ++i) {
            values[i] = static_cast<float>(raw[i] >> 8) / 255.0f;
        }
    } else if (spec.format == OIIO::TypeDesc::UINT8) {
        std::vector<std::uint8_t> raw(n * nc);
        if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT8, raw.data())) {
            throw InputError(path.string() + ": cannot read its pixels (" + in->geterror() + ")");
        }
        for (std::size_t i = 0; i < raw.size(); ++i) {
            values[i] = static_cast<float>(raw[i]) / 255.0f;
        }
    } else if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, values.data())) {
        throw InputError(path.string() + ": cannot read its pixels (" + in->geterror() + ")");
    }
    const bool grey = nc < 3;
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
        std::vector<float>& plane = image.add_channel(names[c]);
        const int source = grey ? 0 : c;
        for (std::size_t i = 0; i < n; ++i) {
            plane[i] = values[i * nc + source];
        }
    }
    image.attributes["ssaobench.file_encoding"] = integer ? "srgb" : "linear";
    return image;
}

void write_png(const std::filesystem::path& path, const std::uint8_t* data, int width, int height,
               int channels) {
    write_atomically(path, [&](const std::filesystem::path& tmp) {
        auto out = OIIO::ImageOutput::create("png"); // the temporary name has no .png
        if (!out) {
            throw std::runtime_error("OpenImageIO has no PNG writer (" + OIIO::geterror() + ")");
        }
        const OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
        if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, data) ||
            !out->close()) {
            throw std::runtime_error(path.string() + ": cannot write PNG (" + out->geterror() +
                                     ")");
        }
    });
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
    return read_with_oiio(path);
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
    write_png(path, rgb.data(), width, height, 3);
}

void write_png_grey8(const std::filesystem::path& path, const std::vector<std::uint8_t>& grey,
                     int width, int height) {
    write_png(path, grey.data(), width, height, 1);
}

} // namespace ssao::metrics
