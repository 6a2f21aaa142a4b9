// The checks read_exr makes on an OpenEXR header before OpenEXR reads it.
// OpenEXR allocates what a header declares before it finds the file too short
// for it: a 4 KB file declaring a 2 GB string attribute made it allocate 2 GB,
// and a 2 KB one with a garbage channel sampling 2 GB of line buffers (both
// found by fuzz/fuzz_exr_compare). The header is a list of attributes (name,
// type, int32 size, value) ended by an empty name; a multi-part file has one
// per part and ends with an empty header. A file without the EXR magic is left
// to OpenEXR, whose message says so.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "common/error.h"
#include "common/image.h"

namespace ssao {

namespace {

std::int32_t int32_at(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) {
        v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
    }
    return static_cast<std::int32_t>(v);
}

// How many float values read_exr allocates for a file: pixel data cannot be
// compressed beyond about 1000:1 (zlib's limit; PIZ and RLE stay near it on
// images with content), so 4096 bytes of floats for each byte of the file, and
// always 2^20 values, refuse no real image; 2^30 is a hard cap.
std::int64_t value_budget(std::int64_t file_bytes) {
    return std::min<std::int64_t>(std::int64_t(1) << 30,
                                  std::max<std::int64_t>(std::int64_t(1) << 20, file_bytes * 1024));
}

// OpenEXR's readers of most attribute types take their own length whatever
// the attribute's size says, and a channel list ends at its empty name, so an
// attribute whose size disagrees makes OpenEXR read the next one from
// elsewhere than this walk (a 3.9 KB file whose channel list overran its size
// by one byte hid a 1.78 GB string attribute so). The lengths of OpenEXR 3.1's
// fixed-size types; a floatvector takes whole floats; 3.1 reads 4 bytes past
// an idmanifest's size, so one is refused. What OpenEXR writes always agrees.
std::string size_disagreement(const std::string& type, std::int32_t size) {
    static const std::map<std::string, int> fixed = {{"box2f", 16},
                                                     {"box2i", 16},
                                                     {"chromaticities", 32},
                                                     {"compression", 1},
                                                     {"deepImageState", 1},
                                                     {"double", 8},
                                                     {"envmap", 1},
                                                     {"float", 4},
                                                     {"int", 4},
                                                     {"keycode", 28},
                                                     {"lineOrder", 1},
                                                     {"m33d", 72},
                                                     {"m33f", 36},
                                                     {"m44d", 128},
                                                     {"m44f", 64},
                                                     {"rational", 8},
                                                     {"tiledesc", 9},
                                                     {"timecode", 8},
                                                     {"v2d", 16},
                                                     {"v2f", 8},
                                                     {"v2i", 8},
                                                     {"v3d", 24},
                                                     {"v3f", 12},
                                                     {"v3i", 12}};
    if (const auto it = fixed.find(type); it != fixed.end() && it->second != size) {
        return "OpenEXR reads " + std::to_string(it->second);
    }
    if (type == "floatvector" && size % 4 != 0) {
        return "OpenEXR reads whole 4-byte floats";
    }
    if (type == "idmanifest") {
        return "OpenEXR 3.1 reads 4 bytes more than an idmanifest declares";
    }
    return "";
}

struct HeaderWalk {
    const std::filesystem::path& path;
    std::ifstream in;
    std::int64_t file_bytes;
    std::set<std::string> channel_names{};
    std::int64_t width = 0, height = 0;

    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(path.string() + ": not a readable OpenEXR file (" + what + ")");
    }

    std::string read_name() {
        std::string out;
        for (char c; in.get(c) && out.size() <= 255;) {
            if (c == '\0') {
                return out;
            }
            out += c;
        }
        fail("a name in its header runs past 255 characters or the end of the file");
    }

    // Channel entries: name, int32 pixel type, 4 bytes, int32 x and y
    // sampling; an empty name ends the list, which must then end where its
    // size says. The file's own list, "channels", is counted across repeats,
    // as OpenEXR merges them.
    void read_channel_list(const std::string& attribute, std::int32_t size) {
        const std::int64_t start = in.tellg();
        for (std::string name = read_name(); !name.empty(); name = read_name()) {
            std::string entry(16, '\0');
            if (!in.read(entry.data(), 16)) {
                fail("the channel list '" + attribute + "' is cut short");
            }
            if (attribute == "channels") {
                check_channel(name, entry);
            }
        }
        const std::int64_t taken = static_cast<std::int64_t>(in.tellg()) - start;
        if (taken != size) {
            fail("the channel list '" + attribute + "' takes " + std::to_string(taken) +
                 " bytes; its size says " + std::to_string(size));
        }
    }

    void check_channel(const std::string& name, const std::string& entry) {
        const std::int32_t type = int32_at(entry, 0);
        if (type < 0 || type > 2) {
            fail("channel '" + name + "' has pixel type " + std::to_string(type));
        }
        if (int32_at(entry, 8) != 1 || int32_at(entry, 12) != 1) {
            fail("channel '" + name +
                 "' is subsampled; ssaobench reads full-resolution "
                 "channels only");
        }
        channel_names.insert(name);
    }

    void read_data_window(const std::string& v) {
        width = std::int64_t(int32_at(v, 8)) - int32_at(v, 0) + 1;
        height = std::int64_t(int32_at(v, 12)) - int32_at(v, 4) + 1;
    }

    // The values the header declares; InputError beyond what the file can hold.
    std::int64_t checked_values() const {
        if (width <= 0 || height <= 0) {
            fail("its data window is empty (" + std::to_string(width) + " x " +
                 std::to_string(height) + " pixels)");
        }
        const std::int64_t budget = value_budget(file_bytes);
        const std::int64_t channels = static_cast<std::int64_t>(channel_names.size());
        const std::int64_t c = std::max<std::int64_t>(channels, 1);
        if (width > budget || height > budget || width * height * c > budget) {
            throw InputError(path.string() + ": " + std::to_string(width) + " x " +
                             std::to_string(height) + " pixels of " + std::to_string(channels) +
                             " channels from " + std::to_string(file_bytes) +
                             " bytes is more than the " + std::to_string(budget) +
                             " values ssaobench reads from a file of that size (1024 a byte, at "
                             "least 2^20, at most 2^30): its pixel data cannot be there");
        }
        return width * height * c;
    }

    // One attribute; false at the empty name that ends a header.
    bool read_attribute() {
        const std::string name = read_name();
        if (name.empty()) {
            return false;
        }
        const std::string type = read_name();
        char size_bytes[4];
        if (!in.read(size_bytes, 4)) {
            fail("its header is cut short");
        }
        const std::int32_t size = int32_at(std::string(size_bytes, 4), 0);
        const std::int64_t left = file_bytes - static_cast<std::int64_t>(in.tellg());
        if (size < 0 || size > left) {
            fail("attribute '" + name + "' declares " + std::to_string(size) +
                 " bytes; the file has " + std::to_string(left) + " left");
        }
        if (const std::string why = size_disagreement(type, size); !why.empty()) {
            fail("attribute '" + name + "' of type " + type + " declares " + std::to_string(size) +
                 " bytes; " + why);
        }
        if (type == "chlist") {
            read_channel_list(name, size);
        } else if (name == "dataWindow" && type == "box2i") {
            std::string value(16, '\0');
            in.read(value.data(), 16);
            read_data_window(value);
        } else {
            in.seekg(size, std::ios::cur);
        }
        return true;
    }
};

} // namespace

std::int64_t check_exr_header(const std::filesystem::path& path) {
    HeaderWalk walk{path, std::ifstream(path, std::ios::binary),
                    static_cast<std::int64_t>(std::filesystem::file_size(path))};
    char head[8];
    if (!walk.in.read(head, 8) || std::memcmp(head, "\x76\x2f\x31\x01", 4) != 0) {
        return 0;
    }
    const bool multipart = (static_cast<unsigned char>(head[5]) & 0x10) != 0; // flag bit 12
    std::int64_t values = 0;
    do {
        walk.channel_names.clear();
        walk.width = walk.height = 0;
        while (walk.read_attribute()) {
        }
        values = std::max(values, walk.checked_values());
    } while (multipart && walk.in.peek() != 0 && walk.in.peek() != EOF);
    return values;
}

} // namespace ssao
