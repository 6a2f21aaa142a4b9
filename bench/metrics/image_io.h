// Image files for the metrics: EXR through the project's read_exr (named
// channels, attributes), other formats (PNG, BMP, TGA, ...) through stb_image
// as the FLIP tool loads them (flip.md section 1); PNG pictures through the
// project's PNG writer, written to a temporary name and renamed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "bench/metrics/metric_image.h"
#include "common/image.h"

namespace ssao::metrics {

// EXR: read_exr. Any other format stb_image reads: channels R, G, B (grey
// copied into all three, alpha dropped). 8-bit values are divided by 255;
// 16-bit ones keep their high byte, then / 255 (flip.md section 1); the
// attribute "ssaobench.file_encoding" is then "srgb". Float files are read
// as they are ("linear"). Throws InputError naming the file.
ImageChannels read_image(const std::filesystem::path& path);

// The R, G, B planes of an image read by read_image.
Planes rgb_planes(const ImageChannels& image, const std::filesystem::path& path);

// Writes 8-bit RGB (3 bytes a pixel, rows from the top) or grey (1 byte) as
// PNG, through a temporary name.
void write_png_rgb8(const std::filesystem::path& path, const std::vector<std::uint8_t>& rgb,
                    int width, int height);
void write_png_grey8(const std::filesystem::path& path, const std::vector<std::uint8_t>& grey,
                     int width, int height);

} // namespace ssao::metrics
