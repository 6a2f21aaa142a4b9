// FLIP's colour tables and their lookup (flip.md section 6).
#include "bench/metrics/colour_map.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.h"

namespace ssao::metrics {

namespace {

std::uint8_t to_byte(float c) {
    return static_cast<std::uint8_t>(static_cast<int>(255.0f * std::clamp(c, 0.0f, 1.0f) + 0.5f));
}

} // namespace

ColourMap read_colour_map(const std::filesystem::path& csv) {
    std::ifstream in(csv);
    if (!in) {
        throw InputError(csv.string() + ": cannot read the colour table");
    }
    ColourMap map;
    map.name = csv.stem().string();
    std::string line;
    int line_no = 0;
    std::array<bool, 256> seen{};
    int rows = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty() || line == "\r" || (line_no == 1 && line.rfind("index", 0) == 0)) {
            continue;
        }
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream fields(line);
        int index = -1;
        float r = -1, g = -1, b = -1;
        if (!(fields >> index >> r >> g >> b) || index < 0 || index > 255 || seen[index] ||
            !(r >= 0 && r <= 1 && g >= 0 && g <= 1 && b >= 0 && b <= 1)) {
            throw InputError(csv.string() + ":" + std::to_string(line_no) +
                             ": expected 'index,r,g,b' with a new index in 0..255 and values in "
                             "[0, 1]");
        }
        seen[index] = true;
        map.rgb[index] = {r, g, b};
        ++rows;
    }
    if (rows != 256) {
        throw InputError(csv.string() + ": expected 256 entries, found " + std::to_string(rows));
    }
    return map;
}

std::filesystem::path colour_map_path(const std::string& name) {
    return std::filesystem::path(SSAOBENCH_SHARED_DIR) / "metrics" / ("flip-" + name + ".csv");
}

std::optional<ColourMap> find_colour_map(const std::string& name) {
    const std::filesystem::path path = colour_map_path(name);
    if (!std::filesystem::exists(path)) {
        return std::nullopt;
    }
    return read_colour_map(path);
}

std::vector<std::uint8_t> colour_mapped(const std::vector<float>& values, const ColourMap* map) {
    std::vector<std::uint8_t> rgb(values.size() * 3);
    for (std::size_t i = 0; i < values.size(); ++i) {
        const float e = std::isnan(values[i]) ? 0.0f : values[i];
        if (map) {
            const int index = static_cast<int>(std::clamp(e, 0.0f, 1.0f) * 255.0f + 0.5f) % 256;
            for (int c = 0; c < 3; ++c) {
                rgb[3 * i + c] = to_byte(map->rgb[index][c]);
            }
        } else {
            const std::uint8_t v = to_byte(e);
            rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = v;
        }
    }
    return rgb;
}

} // namespace ssao::metrics
