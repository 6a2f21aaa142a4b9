// Wavefront OBJ + MTL loader on tinyobjloader (polygons fan-triangulated).
// Materials give Kd as base colour and map_d as alpha mask (its alpha channel
// where it has one, else its luminance; cutoff 0.5). A material without map_d
// whose map_Kd image has an alpha channel that cuts somewhere is alpha-tested
// by that channel, as foliage exporters write it (the scrub pine's needles);
// an RGB map_Kd, or one whose alpha is opaque everywhere, adds no mask. Other
// maps are ignored: AO needs none of them.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

#include <stb_image.h>
#include <tiny_obj_loader.h>

#include "common/error.h"
#include "scenes/loaders/model_loader.h"

namespace ssao {

namespace {

AlphaMask decode_mask(const std::filesystem::path& file, bool has_alpha) {
    int w = 0;
    int h = 0;
    int comps = 0;
    unsigned char* pixels = stbi_load(file.c_str(), &w, &h, &comps, has_alpha ? 4 : 1);
    if (!pixels) {
        throw InputError(file.string() + ": cannot decode alpha mask (" + stbi_failure_reason() +
                         ")");
    }
    AlphaMask mask;
    mask.width = w;
    mask.height = h;
    mask.alpha.resize(static_cast<std::size_t>(w) * h);
    const int stride = has_alpha ? 4 : 1;
    for (int y = 0; y < h; ++y) {
        // OBJ's v = 0 is the image's bottom row: flip so that row 0 is v = 0.
        const unsigned char* row = pixels + static_cast<std::size_t>(h - 1 - y) * w * stride;
        for (int x = 0; x < w; ++x) {
            mask.alpha[static_cast<std::size_t>(y) * w + x] = row[x * stride + stride - 1];
        }
    }
    stbi_image_free(pixels);
    return mask;
}

// Decoded masks by file: many materials share one atlas (Lost Empire's 14).
class MaskImages {
  public:
    explicit MaskImages(std::filesystem::path dir) : dir_(std::move(dir)) {}

    AlphaMask from_map_d(const std::string& name, const std::string& material) {
        const std::filesystem::path file = dir_ / name;
        int w = 0, h = 0, comps = 0;
        if (!stbi_info(file.c_str(), &w, &h, &comps)) {
            throw InputError(file.string() + ": alpha mask (map_d) of material '" + material +
                             "' is missing or not a readable image");
        }
        return cached(file, comps == 2 || comps == 4);
    }

    // The map_Kd image's alpha when it has one that cuts; none otherwise. An
    // unreadable map_Kd is left to what reads colour: AO does not need it.
    std::optional<AlphaMask> from_map_kd(const std::string& name) {
        const std::filesystem::path file = dir_ / name;
        int w = 0, h = 0, comps = 0;
        if (!stbi_info(file.c_str(), &w, &h, &comps) || (comps != 2 && comps != 4)) {
            return std::nullopt;
        }
        AlphaMask mask = cached(file, true);
        const bool cuts = std::any_of(mask.alpha.begin(), mask.alpha.end(), [&](std::uint8_t a) {
            return static_cast<float>(a) / 255.0f < mask.cutoff;
        });
        return cuts ? std::optional<AlphaMask>(std::move(mask)) : std::nullopt;
    }

  private:
    const AlphaMask& cached(const std::filesystem::path& file, bool has_alpha) {
        const std::string key = file.string() + (has_alpha ? "#a" : "#l");
        auto it = masks_.find(key);
        if (it == masks_.end()) {
            it = masks_.emplace(key, decode_mask(file, has_alpha)).first;
        }
        return it->second;
    }

    std::filesystem::path dir_;
    std::map<std::string, AlphaMask> masks_;
};

std::vector<Material> obj_materials(const std::vector<tinyobj::material_t>& mats,
                                    const std::filesystem::path& dir) {
    std::vector<Material> out;
    MaskImages images(dir);
    for (const tinyobj::material_t& m : mats) {
        Material mat{m.name, glm::vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]), std::nullopt};
        if (!m.alpha_texname.empty()) {
            mat.alpha_mask = images.from_map_d(m.alpha_texname, m.name);
        } else if (!m.diffuse_texname.empty()) {
            mat.alpha_mask = images.from_map_kd(m.diffuse_texname);
        }
        out.push_back(std::move(mat));
    }
    out.push_back(Material{"default", glm::vec3(0.8f), std::nullopt});
    return out;
}

struct IndexKey {
    int v, n, t;
    bool operator==(const IndexKey&) const = default;
};
struct IndexKeyHash {
    std::size_t operator()(const IndexKey& k) const {
        return (static_cast<std::size_t>(k.v) * 73856093u) ^
               (static_cast<std::size_t>(k.n) * 19349663u) ^
               (static_cast<std::size_t>(k.t) * 83492791u);
    }
};

class ObjBuilder {
  public:
    ObjBuilder(const tinyobj::attrib_t& attrib, std::string source, Scene& scene)
        : attrib_(attrib), source_(std::move(source)), scene_(scene) {}

    std::uint32_t vertex(const tinyobj::index_t& idx, bool want_uv) {
        if (idx.texcoord_index >= 0) { // checked whether a mask reads it or not
            check(idx.texcoord_index, attrib_.texcoords.size() / 2, "texture coordinate");
        }
        const IndexKey key{idx.vertex_index, idx.normal_index, want_uv ? idx.texcoord_index : -1};
        const auto [it, inserted] =
            map_.try_emplace(key, static_cast<std::uint32_t>(scene_.positions.size()));
        if (inserted) {
            add(key);
        }
        return it->second;
    }

  private:
    void check(int index, std::size_t available, const char* what) const {
        if (index < 0 || static_cast<std::size_t>(index) >= available) {
            throw InputError(source_ + ": a face refers to " + what + " " +
                             std::to_string(index + 1) + ", but the file has " +
                             std::to_string(available));
        }
    }
    void add(const IndexKey& key) {
        check(key.v, attrib_.vertices.size() / 3, "vertex");
        const auto& v = attrib_.vertices;
        scene_.positions.emplace_back(v[3 * key.v], v[3 * key.v + 1], v[3 * key.v + 2]);
        glm::vec3 n(0.0f);
        if (key.n >= 0) {
            check(key.n, attrib_.normals.size() / 3, "normal");
            n = glm::vec3(attrib_.normals[3 * key.n], attrib_.normals[3 * key.n + 1],
                          attrib_.normals[3 * key.n + 2]);
        }
        scene_.normals.push_back(n); // zero normals are computed later
        glm::vec2 uv(0.0f);
        if (key.t >= 0) {
            check(key.t, attrib_.texcoords.size() / 2, "texture coordinate");
            uv = glm::vec2(attrib_.texcoords[2 * key.t], attrib_.texcoords[2 * key.t + 1]);
        }
        scene_.uvs.push_back(uv);
    }

    const tinyobj::attrib_t& attrib_;
    std::string source_;
    Scene& scene_;
    std::unordered_map<IndexKey, std::uint32_t, IndexKeyHash> map_;
};

// tinyobjloader's triangulation takes time quadratic in a face's vertices
// (two million: hours); real polygons have a few dozen.
constexpr std::size_t kMaxFaceVertices = 1024;

std::string at_line(const std::filesystem::path& path, std::size_t number) {
    return path.string() + ":" + std::to_string(number) + ": ";
}

// Every coordinate must be a finite number: tinyobjloader reads "nan" and
// "inf" as 0 without a word.
void check_vertex_line(const std::filesystem::path& path, std::size_t number,
                       const std::string& line) {
    const char* p = line.c_str() + 2;
    for (int axis = 0; axis < 3; ++axis) {
        char* end = nullptr;
        const double value = std::strtod(p, &end);
        if (end == p || !std::isfinite(value)) {
            throw InputError(at_line(path, number) +
                             "vertex has a missing or non-finite coordinate: '" + line + "'");
        }
        p = end;
    }
}

// At most kMaxFaceVertices corners, each index within int (tinyobjloader
// would wrap a larger one into another number).
void check_face_line(const std::filesystem::path& path, std::size_t number,
                     const std::string& line) {
    std::istringstream corners(line);
    corners.ignore(2); // "f "
    std::size_t count = 0;
    for (std::string corner; corners >> corner; ++count) {
        std::istringstream parts(corner);
        for (std::string index; std::getline(parts, index, '/');) {
            errno = 0;
            const long long value = index.empty() ? 0 : std::strtoll(index.c_str(), nullptr, 10);
            if (errno == ERANGE || value > std::numeric_limits<int>::max() ||
                value < -std::numeric_limits<int>::max()) {
                throw InputError(at_line(path, number) + "face index " + index +
                                 " is out of range (at most " +
                                 std::to_string(std::numeric_limits<int>::max()) + ")");
            }
        }
    }
    if (count > kMaxFaceVertices) {
        throw InputError(at_line(path, number) + "a face with " + std::to_string(count) +
                         " vertices; at most " + std::to_string(kMaxFaceVertices) +
                         " (its triangulation takes time quadratic in the count)");
    }
}

// The numbers of a material library that decide a render (Kd, the shading's
// colour; d, the dissolve): each a whole finite number. tinyobjloader reads
// what it cannot parse ("nan") as 0 without a word: a black material.
void check_mtl_numbers(const std::filesystem::path& mtl, const std::filesystem::path& model) {
    std::ifstream in(mtl);
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        std::istringstream fields(line);
        std::string key;
        fields >> key;
        const std::size_t wanted = key == "Kd" ? 3 : key == "d" ? 1 : 0;
        for (std::size_t i = 0; i < wanted; ++i) {
            std::string token;
            fields >> token;
            char* end = nullptr;
            const double v = std::strtod(token.c_str(), &end);
            if (token.empty() || *end != '\0' || !std::isfinite(v) || v < 0 ||
                (key == "d" && v > 1)) {
                throw InputError(
                    at_line(mtl, number) + key + " '" + token + "': expected " +
                    (key == "d" ? "a dissolve in [0, 1]" : "three finite numbers >= 0") +
                    " (a material library of " + model.string() + ")");
            }
        }
    }
}

// A material library the file names must be there (tinyobjloader only warns).
void check_mtllib_line(const std::filesystem::path& path, std::size_t number,
                       const std::string& line) {
    std::istringstream names(line);
    names.ignore(7); // "mtllib "
    for (std::string name; names >> name;) {
        std::error_code ec; // a name the system cannot look up (too long) is not found either
        if (!std::filesystem::exists(path.parent_path() / name, ec)) {
            throw InputError(at_line(path, number) + "material library '" + name +
                             "' not found beside the file" + (ec ? " (" + ec.message() + ")" : ""));
        }
        check_mtl_numbers(path.parent_path() / name, path);
    }
}

// The checks tinyobjloader does not make, one pass over the lines first.
void check_lines(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        if (line.size() >= 2 && (line[1] == ' ' || line[1] == '\t')) {
            if (line[0] == 'v') {
                check_vertex_line(path, number, line);
            } else if (line[0] == 'f') {
                check_face_line(path, number, line);
            }
        } else if (line.rfind("mtllib", 0) == 0 && line.size() > 7) {
            check_mtllib_line(path, number, line);
        }
    }
}

} // namespace

Scene load_obj(const std::filesystem::path& path) {
    const std::string source = path.string();
    check_lines(path);
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = path.parent_path().string();
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(source, config)) {
        throw InputError(source + ": not a readable OBJ file (" + reader.Error() + ")");
    }
    Scene scene;
    scene.name = path.stem().string();
    scene.materials = obj_materials(reader.GetMaterials(), path.parent_path());
    const auto default_material = static_cast<std::uint32_t>(scene.materials.size() - 1);
    ObjBuilder builder(reader.GetAttrib(), source, scene);
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const tinyobj::mesh_t& mesh = shape.mesh;
        std::size_t offset = 0;
        for (std::size_t f = 0; f < mesh.num_face_vertices.size();
             offset += mesh.num_face_vertices[f++]) {
            if (mesh.num_face_vertices[f] != 3) {
                continue; // triangulation failed for this face: it carries no surface
            }
            const int mat_id = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
            const std::uint32_t material =
                mat_id >= 0 && static_cast<std::uint32_t>(mat_id) < default_material
                    ? static_cast<std::uint32_t>(mat_id)
                    : default_material;
            const bool want_uv = scene.materials[material].alpha_mask.has_value();
            glm::uvec3 tri;
            for (int k = 0; k < 3; ++k) {
                tri[k] = builder.vertex(mesh.indices[offset + k], want_uv);
            }
            scene.triangles.push_back(tri);
            scene.triangle_materials.push_back(material);
        }
    }
    if (!scene.has_alpha_masks()) {
        scene.uvs.clear();
    }
    finalize_geometry(scene, source);
    return scene;
}

} // namespace ssao
