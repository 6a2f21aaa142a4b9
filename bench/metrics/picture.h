// An 8-bit RGB canvas with a small built-in 5x7 bitmap font, for the
// legends of the metric pictures (no font files needed).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ssao::metrics {

using Rgb8 = std::array<std::uint8_t, 3>;

struct Canvas {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb; // 3 bytes a pixel, rows from the top

    Canvas(int w, int h, Rgb8 fill);
    void set(int x, int y, Rgb8 c);
    void fill_rect(int x, int y, int w, int h, Rgb8 c);
    // Upper case letters, digits and " .-<>=:%()"; others draw a box.
    void text(int x, int y, const std::string& s, int scale, Rgb8 c);
    static int text_width(const std::string& s, int scale) {
        return static_cast<int>(s.size()) * 6 * scale;
    }
    static int text_height(int scale) { return 7 * scale; }
};

} // namespace ssao::metrics
