#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "common/error.h"
#include "common/image.h"
#include "scenes/loaders/model_loader.h"
#include "tests/test_util.h"

namespace ssao {
namespace {

using test::TempDir;
using test::write_text;

const char* kQuadObj = R"(mtllib quad.mtl
v 0 0 0
v 1 0 0
v 1 0 -1
v 0 0 -1
usemtl red
f 1 2 3 4
)";

TEST(ObjLoader, TriangulatesQuadsComputesNormalsAndReadsMaterials) {
    TempDir dir;
    write_text(dir / "quad.obj", kQuadObj);
    write_text(dir / "quad.mtl", "newmtl red\nKd 0.9 0.1 0.1\n");
    const Scene s = load_model(dir / "quad.obj");
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.stats.computed_normals, 4u);
    for (const glm::vec3& n : s.normals) {
        EXPECT_NEAR(n.y, 1.0f, 1e-6f);
    }
    EXPECT_FLOAT_EQ(s.materials[s.triangle_materials[0]].base_color.x, 0.9f);
}

TEST(ObjLoader, DropsAndCountsDegenerateTriangles) {
    TempDir dir;
    write_text(dir / "d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 1 1 3\n");
    const Scene s = load_model(dir / "d.obj");
    EXPECT_EQ(s.triangles.size(), 1u);
    EXPECT_EQ(s.stats.dropped_degenerate, 2u);
}

void expect_input_error(const std::filesystem::path& path, const std::string& fragment) {
    try {
        load_model(path);
        FAIL() << "no error for " << path;
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.string()), std::string::npos) << what;
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
}

TEST(ObjLoader, BadInputNamesTheFileAndTheProblem) {
    TempDir dir;
    write_text(dir / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    expect_input_error(dir / "nan.obj", "non-finite");
    write_text(dir / "inf.obj", "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n");
    expect_input_error(dir / "inf.obj", "non-finite");
    write_text(dir / "short.obj", "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n");
    expect_input_error(dir / "short.obj", "short.obj:2");
    write_text(dir / "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    expect_input_error(dir / "range.obj", "vertex 9");
    write_text(dir / "empty.obj", "this is not an obj file\n");
    expect_input_error(dir / "empty.obj", "no usable triangles");
    expect_input_error(dir / "missing.obj", "no such");
    write_text(dir / "model.ply", "ply\n");
    expect_input_error(dir / "model.ply", "unknown model format");
    // An index beyond int was wrapped into another number.
    write_text(dir / "huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n");
    expect_input_error(dir / "huge.obj", "huge.obj:4: face index 99999999999 is out of range");
    // A library named but not there was accepted without a word.
    write_text(dir / "nomtl.obj", "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    expect_input_error(dir / "nomtl.obj", "nomtl.obj:1: material library 'gone.mtl' not found");
    // Found by fuzz/fuzz_obj: a name longer than the system allows threw
    // filesystem_error ("failure", exit 1); so did a model path of that kind.
    const std::string long_name(300, 'm');
    write_text(dir / "longmtl.obj",
               "mtllib " + long_name + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    expect_input_error(dir / "longmtl.obj", "not found beside the file (File name too long)");
    expect_input_error(dir / (long_name + ".obj"), "no such file (File name too long)");
    // A path that exists but is no file was "no such model file" too: now
    // it is said what it is (a folder; a device, which reads as empty).
    std::filesystem::create_directories(dir / "folder.obj");
    expect_input_error(dir / "folder.obj", "folder.obj: a folder, not a model file");
    expect_input_error("/dev/null", "/dev/null: a device, FIFO or socket, not a model file");
}

// A face of 100,000 corners took 20 s in tinyobjloader's triangulation (its
// time grows with the square of the count): refused at once by the pre-scan,
// naming the line; one of the largest accepted size still loads.
TEST(ObjLoader, HugeFacesAreRefusedNamingTheLine) {
    TempDir dir;
    const auto polygon = [](int corners) {
        std::string text;
        for (int i = 0; i < corners; ++i) {
            const double a = 6.283185307179586 * i / corners;
            text +=
                "v " + std::to_string(std::cos(a)) + " 0 " + std::to_string(-std::sin(a)) + "\n";
        }
        text += "f";
        for (int i = 1; i <= corners; ++i) {
            text += ' ';
            text += std::to_string(i); // (" " + s: GCC 12's false -Wrestrict)
        }
        return text + "\n";
    };
    write_text(dir / "huge_face.obj", polygon(100000));
    expect_input_error(dir / "huge_face.obj", "huge_face.obj:100001: a face with 100000 vertices");
    write_text(dir / "big_face.obj", polygon(1024));
    EXPECT_GT(load_model(dir / "big_face.obj").triangles.size(), 1000u);
}

TEST(ObjLoader, AlphaMaskFromMapD) {
    TempDir dir;
    // A 2x1 grey PGM is not readable by stb; use a tiny binary PPM-free path:
    // write a 2x2 8-bit greyscale PNG through our PNG writer (sRGB of 0 and 1
    // are exact), left column transparent.
    write_png_grey(dir / "mask.png", {0.0f, 1.0f, 0.0f, 1.0f}, 2, 2);
    write_text(dir / "leaf.mtl", "newmtl leaf\nKd 0.2 0.6 0.2\nmap_d mask.png\n");
    write_text(dir / "leaf.obj",
               "mtllib leaf.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
               "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl leaf\nf 1/1 2/2 3/3 4/4\n");
    const Scene s = load_model(dir / "leaf.obj");
    ASSERT_TRUE(s.has_alpha_masks());
    const AlphaMask& m = *s.materials[s.triangle_materials[0]].alpha_mask;
    EXPECT_FALSE(m.opaque_at({0.25f, 0.5f}));
    EXPECT_TRUE(m.opaque_at({0.75f, 0.5f}));
    EXPECT_EQ(s.uvs.size(), s.positions.size());

    write_text(dir / "nomask.mtl", "newmtl leaf\nmap_d absent.png\n");
    write_text(dir / "nomask.obj",
               "mtllib nomask.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl leaf\nf 1 2 3\n");
    EXPECT_THROW(load_model(dir / "nomask.obj"), InputError);
}

// Foliage exporters cut leaves by map_Kd's alpha (the scrub pine): with no
// map_d, an RGBA map_Kd whose alpha cuts is the mask; an opaque RGBA or an
// RGB map_Kd adds none; map_d wins where both are given.
TEST(ObjLoader, AlphaMaskFromMapKdAlpha) {
    TempDir dir;
    // 2 x 2 RGBA, left column transparent; the same colours fully opaque.
    write_png_bytes(dir / "leaf.png", 2, 2, 4, {9, 9, 9, 0, 9, 9, 9, 255, 9, 9, 9, 0, 9, 9, 9, 255},
                    "");
    write_png_bytes(dir / "solid.png", 2, 2, 4,
                    {9, 9, 9, 255, 9, 9, 9, 255, 9, 9, 9, 255, 9, 9, 9, 255}, "");
    write_png_bytes(dir / "rgb.png", 2, 2, 3, {9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9}, "");
    write_png_grey(dir / "right.png", {1.0f, 0.0f, 1.0f, 0.0f}, 2, 2);
    write_text(dir / "m.mtl", "newmtl cut\nmap_Kd leaf.png\nnewmtl solid\nmap_Kd solid.png\n"
                              "newmtl rgb\nmap_Kd rgb.png\nnewmtl both\nmap_Kd leaf.png\n"
                              "map_d right.png\nnewmtl absent\nmap_Kd absent.png\n");
    std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\n";
    for (const char* m : {"cut", "solid", "rgb", "both", "absent"}) {
        obj += std::string("usemtl ") + m + "\nf 1/1 2/2 3/3\n";
    }
    write_text(dir / "m.obj", obj);
    const Scene s = load_model(dir / "m.obj");
    ASSERT_EQ(s.triangles.size(), 5u);
    const auto mask = [&](int t) { return s.materials[s.triangle_materials[t]].alpha_mask; };
    ASSERT_TRUE(mask(0).has_value());
    EXPECT_FALSE(mask(0)->opaque_at({0.25f, 0.5f}));
    EXPECT_TRUE(mask(0)->opaque_at({0.75f, 0.5f}));
    EXPECT_FALSE(mask(1).has_value());
    EXPECT_FALSE(mask(2).has_value());
    ASSERT_TRUE(mask(3).has_value());
    EXPECT_TRUE(mask(3)->opaque_at({0.25f, 0.5f})); // map_d's, not map_Kd's
    EXPECT_FALSE(mask(3)->opaque_at({0.75f, 0.5f}));
    EXPECT_FALSE(mask(4).has_value()); // a missing colour map is not AO's concern
}

// A glTF file with one triangle (or what `positions` and `indices` say),
// buffer embedded as base64.
std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t b = (bytes[i] << 16) |
                                ((i + 1 < bytes.size() ? bytes[i + 1] : 0) << 8) |
                                (i + 2 < bytes.size() ? bytes[i + 2] : 0);
        out += table[(b >> 18) & 63];
        out += table[(b >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(b >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[b & 63] : '=';
    }
    return out;
}

std::string
gltf(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices,
     const std::string& node_extra = "",
     const std::string& material =
         R"({"name": "m", "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 1]}})") {
    std::vector<unsigned char> bytes(positions.size() * 4 + indices.size() * 4);
    std::memcpy(bytes.data(), positions.data(), positions.size() * 4);
    std::memcpy(bytes.data() + positions.size() * 4, indices.data(), indices.size() * 4);
    const std::size_t pos_bytes = positions.size() * 4;
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0)" +
           node_extra + R"(}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
      "materials": [)" +
           material + R"(],
      "buffers": [{"byteLength": )" +
           std::to_string(bytes.size()) + R"(, "uri": "data:application/octet-stream;base64,)" +
           base64(bytes) + R"("}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": )" +
           std::to_string(pos_bytes) + R"(}, {"buffer": 0, "byteOffset": )" +
           std::to_string(pos_bytes) + R"(, "byteLength": )" + std::to_string(indices.size() * 4) +
           R"(}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": )" +
           std::to_string(positions.size() / 3) + R"(, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5125, "count": )" +
           std::to_string(indices.size()) + R"(, "type": "SCALAR"}]})";
}

TEST(GltfLoader, ReadsGeometryMaterialsAndNodeTransforms) {
    TempDir dir;
    write_text(dir / "tri.gltf",
               gltf({0, 0, 0, 1, 0, 0, 0, 0, -1}, {0, 1, 2}, R"(, "translation": [0, 2, 0])"));
    const Scene s = load_model(dir / "tri.gltf");
    ASSERT_EQ(s.triangles.size(), 1u);
    EXPECT_DOUBLE_EQ(s.positions[1].y, 2.0);
    EXPECT_NEAR(s.normals[0].y, 1.0f, 1e-6f); // computed: the file has none
    EXPECT_FLOAT_EQ(s.materials[s.triangle_materials[0]].base_color.z, 0.6f);
}

TEST(GltfLoader, AlphaMaskMaterial) {
    TempDir dir;
    write_text(dir / "mask.gltf", gltf({0, 0, 0, 1, 0, 0, 0, 0, -1}, {0, 1, 2}, "",
                                       R"({"name": "leaf", "alphaMode": "MASK", "alphaCutoff": 0.3,
                        "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.6, 0.2, 0.25]}})"));
    const Scene s = load_model(dir / "mask.gltf");
    ASSERT_TRUE(s.has_alpha_masks());
    const AlphaMask& m = *s.materials[s.triangle_materials[0]].alpha_mask;
    EXPECT_FLOAT_EQ(m.cutoff, 0.3f);
    EXPECT_FALSE(m.opaque_at({0.5f, 0.5f})); // alpha 0.25 < cutoff 0.3
}

TEST(GltfLoader, BadInputNamesTheFileAndTheProblem) {
    TempDir dir;
    write_text(dir / "range.gltf", gltf({0, 0, 0, 1, 0, 0, 0, 0, -1}, {0, 1, 7}));
    expect_input_error(dir / "range.gltf", "out of range");
    write_text(dir / "nan.gltf", gltf({0, 0, 0, std::nanf(""), 0, 0, 0, 0, -1}, {0, 1, 2}));
    expect_input_error(dir / "nan.gltf", "non-finite");
    write_text(dir / "broken.gltf", "{\"asset\": ");
    expect_input_error(dir / "broken.gltf", "not a valid glTF");
    write_text(dir / "broken.glb", "glTF garbage");
    expect_input_error(dir / "broken.glb", "not a valid glTF");
    expect_input_error(dir / "absent.glb", "no such");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// Found by fuzz/fuzz_gltf: float indices were NaN (undefined behaviour when
// printed), a count near 2^64 wrapped the bounds check (then bad_alloc,
// "failure", exit 1), and a material index was not checked.
TEST(GltfLoader, IndicesCountsAndMaterialIndicesAreChecked) {
    TempDir dir;
    const std::string good = gltf({0, 0, 0, 1, 0, 0, 0, 0, -1}, {0, 1, 2});
    write_text(dir / "float.gltf", replaced(good, "5125", "5126"));
    expect_input_error(dir / "float.gltf", "must be scalars of unsigned byte, short or int");
    write_text(dir / "wrap.gltf", replaced(good, R"("count": 3, "type": "SCALAR")",
                                           R"("count": 4611686018427387904, "type": "SCALAR")"));
    expect_input_error(dir / "wrap.gltf", "reads past its buffer");
    // a material index past the list was read out of bounds
    write_text(dir / "material.gltf", replaced(good, R"("material": 0)", R"("material": 5)"));
    expect_input_error(dir / "material.gltf", "refers to missing material 5 (1 materials)");
    // a node scale of 1e300: "no usable triangles", naming no node
    write_text(dir / "scale.gltf",
               gltf({0, 0, 0, 1, 0, 0, 0, 0, -1}, {0, 1, 2}, R"(, "scale": [1e300, 1, 1])"));
    expect_input_error(dir / "scale.gltf", "node 0, mesh");
    expect_input_error(dir / "scale.gltf", "beyond 1e30 or not finite");
    // four indices of a triangle list: the fourth was dropped without a word
    const std::string four = gltf({0, 0, 0, 1, 0, 0, 0, 0, -1}, {0, 1, 2, 0});
    write_text(dir / "four.gltf", four);
    expect_input_error(dir / "four.gltf", "4 indices, not a multiple of 3");
}

// A material's numbers are checked as the geometry's are: a NaN Kd shaded
// black, a NaN dissolve passed, without a word (issue 34, class 2).
TEST(ObjLoader, MaterialNumbersAreCheckedNamingTheMaterialAndField) {
    TempDir dir;
    const std::string obj = "mtllib m.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    write_text(dir / "kd.obj", obj);
    write_text(dir / "m.mtl", "newmtl red\nKd nan 0 0\n");
    expect_input_error(dir / "kd.obj", "m.mtl:2: Kd 'nan': expected three finite numbers");
    write_text(dir / "m.mtl", "newmtl red\nKd 1 0 0\nd nan\n");
    expect_input_error(dir / "kd.obj", "m.mtl:3: d 'nan': expected a dissolve in [0, 1]");
    write_text(dir / "m.mtl", "newmtl red\nKd 1 0 0\nd 0.5\n");
    EXPECT_NO_THROW(load_model(dir / "kd.obj"));
    // A texture coordinate out of range was taken unless a mask read it.
    write_text(dir / "vt.obj", "vt 0 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/9 3/1\n");
    expect_input_error(dir / "vt.obj", "texture coordinate 9, but the file has 1");
}

// An alpha-mask lookup turned a NaN texture coordinate into a texel index.
TEST(Geometry, NonFiniteTextureCoordinatesAreRefused) {
    Scene s;
    s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, -1}};
    s.triangles = {{0, 1, 2}};
    s.uvs = {{0, 0}, {std::numeric_limits<float>::infinity(), 0}, {0, 1}};
    try {
        finalize_geometry(s, "model.x");
        FAIL() << "a texture coordinate of inf was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("model.x: vertex 1 has a texture coordinate"),
                  std::string::npos)
            << e.what();
    }
}

void expect_exr_error(const std::filesystem::path& path, const std::string& fragment) {
    try {
        read_exr(path);
        FAIL() << "no error for " << path;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
}

// The bytes of `path`, and the same with the data window's maximum corner
// set to (x, y) (a box2i attribute: four int32, min then max).
std::string read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string with_data_window_max(std::string bytes, std::int32_t x, std::int32_t y) {
    const std::string tag = std::string("dataWindow") + '\0' + "box2i" + '\0';
    const std::size_t at = bytes.find(tag);
    EXPECT_NE(at, std::string::npos);
    const std::int32_t corner[2] = {x, y};
    std::memcpy(bytes.data() + at + tag.size() + 4 + 8, corner, 8); // after the size, past min
    return bytes;
}

// The bytes of a 4 x 3 EXR with one channel, AO, written to dir/a.exr.
std::string small_exr_bytes(const TempDir& dir) {
    ImageChannels image(4, 3);
    image.add_channel("AO", 0.5f);
    write_exr(image, dir / "a.exr");
    return read_bytes(dir / "a.exr");
}

// Found by fuzz/fuzz_exr_compare: a 4 KB file declaring a 2 GB string
// attribute made OpenEXR allocate 2 GB before it failed.
TEST(ExrReader, AnAttributeLongerThanTheFileIsRefusedBeforeOpenExrAllocatesIt) {
    TempDir dir;
    ImageChannels image(4, 3);
    image.add_channel("AO", 0.5f);
    image.attributes["note"] = "seven b";
    write_exr(image, dir / "a.exr");
    EXPECT_EQ(read_exr(dir / "a.exr").attributes.at("note"), "seven b");
    std::string bytes = read_bytes(dir / "a.exr");
    const std::string tag = std::string("note") + '\0' + "string" + '\0';
    const std::size_t at = bytes.find(tag);
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at + tag.size(), 4, "\xff\xff\xff\x7f"); // 2^31 - 1 bytes
    write_text(dir / "lie.exr", bytes);
    expect_exr_error(dir / "lie.exr", "attribute 'note' declares 2147483647 bytes");
}

// OpenEXR reads a channel list to its empty name and a fixed-size value to
// its own length whatever their sizes say: a list one byte longer than its
// size (found by fuzz/fuzz_exr_compare) hid a 1.78 GB string attribute from
// the header walk, which OpenEXR then allocated.
TEST(ExrReader, AnAttributeWhoseSizeDisagreesWithWhatOpenExrReadsIsRefused) {
    TempDir dir;
    const std::string bytes = small_exr_bytes(dir);
    const auto with_size = [&](const std::string& tag, std::int32_t size) {
        std::string out = bytes;
        const std::size_t at = out.find(tag);
        EXPECT_NE(at, std::string::npos) << tag;
        std::memcpy(out.data() + at + tag.size(), &size, 4);
        return out;
    };
    const std::string chlist = std::string("channels") + '\0' + "chlist" + '\0';
    std::int32_t list_size = 0; // "AO", NUL, 16 bytes, the ending NUL
    std::memcpy(&list_size, bytes.data() + bytes.find(chlist) + chlist.size(), 4);
    ASSERT_EQ(list_size, 20);
    write_text(dir / "short.exr", with_size(chlist, 19));
    expect_exr_error(dir / "short.exr",
                     "the channel list 'channels' takes 20 bytes; its size says 19");
    write_text(dir / "long.exr", with_size(chlist, 21));
    expect_exr_error(dir / "long.exr", "takes 20 bytes; its size says 21");
    const std::string compression = std::string("compression") + '\0' + "compression" + '\0';
    write_text(dir / "fixed.exr", with_size(compression, 2));
    expect_exr_error(
        dir / "fixed.exr",
        "attribute 'compression' of type compression declares 2 bytes; OpenEXR reads 1");
}

// A header may declare any data window, and OpenEXR allocated its line
// buffers and offset table (and read_exr the pixels) before finding the
// pixels missing; an inverted window gave a negative size.
TEST(ExrReader, AnEmptyOrHugeDataWindowOrASubsampledChannelIsAClearError) {
    TempDir dir;
    const std::string bytes = small_exr_bytes(dir);
    write_text(dir / "empty.exr", with_data_window_max(bytes, -5, 2));
    expect_exr_error(dir / "empty.exr", "its data window is empty (-4 x 3 pixels)");
    // 3 million floats from a few hundred bytes: above the 2^20 floor
    write_text(dir / "big.exr", with_data_window_max(bytes, 999999, 2));
    expect_exr_error(dir / "big.exr", "1000000 x 3 pixels of 1 channels from");
    expect_exr_error(dir / "big.exr", "its pixel data cannot be there");
    std::string sampled = bytes;
    const std::string entry = std::string("AO") + '\0';
    const std::size_t at = sampled.find(entry, sampled.find("chlist"));
    ASSERT_NE(at, std::string::npos);
    const std::int32_t sampling = 0x96969696;
    std::memcpy(sampled.data() + at + entry.size() + 8, &sampling, 4); // x sampling
    write_text(dir / "sampled.exr", sampled);
    expect_exr_error(dir / "sampled.exr", "channel 'AO' is subsampled");
    expect_exr_error(dir / "absent.exr", "no such file");
    std::filesystem::create_directory(dir / "folder.exr");
    expect_exr_error(dir / "folder.exr", "a folder, not an OpenEXR file");
}

} // namespace
} // namespace ssao
