// FLIP's picture colour tables (matplotlib's magma and viridis, 256 entries,
// sRGB-encoded) and flip.md section 6's lookup. The tables are data of
// ../shared, read at run time from SSAOBENCH_SHARED_DIR/metrics/flip-NAME.csv;
// they are not part of the project.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ssao::metrics {

struct ColourMap {
    std::string name;
    std::array<std::array<float, 3>, 256> rgb{};
};

// Reads an index,r,g,b CSV of 256 rows; throws InputError naming the file and
// the line when it is not one.
ColourMap read_colour_map(const std::filesystem::path& csv);
// Where the table NAME ("magma", "viridis") is looked for.
std::filesystem::path colour_map_path(const std::string& name);
// The table, or nothing when its file is absent.
std::optional<ColourMap> find_colour_map(const std::string& name);

// flip.md section 6: index = int(e * 255 + 0.5) mod 256, each channel written
// as int(255 clamp(c, 0, 1) + 0.5). Without a table, e itself in all three
// channels (the grey option). Returns 8-bit RGB.
std::vector<std::uint8_t> colour_mapped(const std::vector<float>& values, const ColourMap* map);

} // namespace ssao::metrics
