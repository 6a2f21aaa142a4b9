#include "renderers/ssao/method_file.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "renderers/shader_library.h"

namespace ssao {

namespace {

const char* kMarker = "/* ssaobench method";

// The 1-based line of byte `offset` of `text`.
int line_of(const std::string& text, std::size_t offset) {
    return 1 +
           static_cast<int>(std::count(
               text.begin(),
               text.begin() + static_cast<std::ptrdiff_t>(std::min(offset, text.size())), '\n'));
}

// Reports a header's errors with the file and the line of the field.
struct Header {
    const std::string& text;
    const std::string& file;
    std::size_t start; // of the JSON in text
    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        const std::size_t at = text.find("\"" + field + "\"", start);
        throw InputError(file + ":" +
                         std::to_string(line_of(text, at == std::string::npos ? start : at)) +
                         ": method header: " + field + ": " + what);
    }
};

std::string text_field(const Header& h, const nlohmann::json& j, const char* key, bool required) {
    if (!j.contains(key)) {
        if (required) {
            h.fail(key, "missing (a string)");
        }
        return "";
    }
    if (!j.at(key).is_string()) {
        h.fail(key, "expected a string");
    }
    return j.at(key).get<std::string>();
}

// A number or a string, as the params column writes it.
std::string value_text(const Header& h, const nlohmann::json& v, const std::string& field) {
    if (v.is_string()) {
        return v.get<std::string>();
    }
    if (v.is_number()) {
        std::ostringstream s;
        s << v.get<double>();
        return s.str();
    }
    h.fail(field, "expected a number or a string");
}

std::pair<double, double> range_field(const Header& h, const nlohmann::json& p,
                                      const std::string& field) {
    const nlohmann::json& r = p.at(field);
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number() ||
        !(r[0].get<double>() <= r[1].get<double>())) {
        h.fail(field, "expected [lowest, highest], two numbers in order");
    }
    return {r[0].get<double>(), r[1].get<double>()};
}

MethodParam parse_param(const Header& h, const nlohmann::json& p) {
    if (!p.is_object() || !p.contains("name") || !p.at("name").is_string()) {
        h.fail("params", "each parameter is an object with a \"name\"");
    }
    MethodParam out;
    out.name = p.at("name").get<std::string>();
    const std::string field = "params." + out.name;
    if (!p.contains("default")) {
        h.fail(field, "missing its \"default\"");
    }
    out.default_value = value_text(h, p.at("default"), field + ".default");
    out.help = p.value("help", "");
    if (p.contains("choices")) {
        if (!p.at("choices").is_array() || p.at("choices").empty()) {
            h.fail(field + ".choices", "expected a list of words");
        }
        for (const auto& c : p.at("choices")) {
            out.choices.push_back(value_text(h, c, field + ".choices"));
        }
        if (std::find(out.choices.begin(), out.choices.end(), out.default_value) ==
            out.choices.end()) {
            h.fail(field + ".default", "'" + out.default_value + "' is not one of its choices");
        }
    }
    if (p.contains("range")) {
        std::tie(out.lowest, out.highest) = range_field(h, p, "range");
    }
    if (p.contains("tune")) {
        std::tie(out.tune_lowest, out.tune_highest) = range_field(h, p, "tune");
        out.tune_log = p.value("log", false);
    }
    return out;
}

OrientationTolerance parse_orientation(const Header& h, const nlohmann::json& o) {
    if (!o.is_object()) {
        h.fail("orientation", "expected an object of tolerances");
    }
    OrientationTolerance t;
    for (auto [key, field] : {std::pair{"unoccluded", &t.unoccluded},
                              {"below", &t.below},
                              {"above", &t.above},
                              {"band_below", &t.band_below},
                              {"band_above", &t.band_above}}) {
        if (o.contains(key)) {
            if (!o.at(key).is_number() || !(o.at(key).get<double>() >= 0)) {
                h.fail(std::string("orientation.") + key, "expected a number >= 0");
            }
            *field = o.at(key).get<double>();
        }
    }
    t.darkens_crease = o.value("darkens_crease", true);
    if (!o.contains("why") || !o.at("why").is_string()) {
        h.fail("orientation.why", "a stated tolerance says why (a string)");
    }
    t.why = o.at("why").get<std::string>();
    return t;
}

nlohmann::json parse_json(const Header& h) {
    const std::size_t end = h.text.find("*/", h.start);
    if (end == std::string::npos) {
        throw InputError(h.file + ":" + std::to_string(line_of(h.text, h.start)) +
                         ": method header: no closing */");
    }
    try {
        return nlohmann::json::parse(h.text.substr(h.start, end - h.start));
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(h.file + ":" + std::to_string(line_of(h.text, h.start + e.byte - 1)) +
                         ": method header: not JSON (" + e.what() + ")");
    }
}

nlohmann::ordered_json param_json(const MethodParam& p) {
    nlohmann::ordered_json j = {{"name", p.name}, {"default", p.default_value}};
    if (!p.choices.empty()) {
        j["choices"] = p.choices;
    }
    if (p.lowest > -1e30 || p.highest < 1e30) {
        j["range"] = {p.lowest, p.highest};
    }
    if (p.tunable()) {
        j["tune"] = {p.tune_lowest, p.tune_highest};
        j["log"] = p.tune_log;
    }
    j["help"] = p.help;
    return j;
}

nlohmann::ordered_json orientation_json(const OrientationTolerance& o) {
    return {{"unoccluded", o.unoccluded},
            {"below", o.below},
            {"above", o.above},
            {"band_below", o.band_below},
            {"band_above", o.band_above},
            {"darkens_crease", o.darkens_crease},
            {"why", o.why}};
}

nlohmann::ordered_json method_header(const SsaoMethod& m) {
    nlohmann::ordered_json j = {{"name", m.name},
                                {"order", m.order},
                                {"citation", m.citation},
                                {"estimates", m.estimates},
                                {"reference_channel", m.reference_channel},
                                {"samples", m.samples},
                                {"layout", m.layout_name},
                                {"min_samples", m.min_samples},
                                {"tags", m.tags},
                                {"compare_with", m.compare_with},
                                {"oracle", m.oracle},
                                {"orientation", orientation_json(m.orientation)},
                                {"params", nlohmann::ordered_json::array()}};
    for (const MethodParam& p : m.params) {
        j["params"].push_back(param_json(p));
    }
    if (!m.layers.empty()) { // named only where read, so that other headers keep their text
        j["layers"] = m.layers;
    }
    return j;
}

} // namespace

nlohmann::ordered_json method_json(const SsaoMethod& method) {
    return method_header(method);
}

bool is_method_file(const std::string& text) {
    return text.find(kMarker) != std::string::npos;
}

SsaoMethod parse_method_file(const std::string& text, const std::string& file,
                             const std::string& shader_name) {
    const std::size_t marker = text.find(kMarker);
    if (marker == std::string::npos) {
        throw InputError(file + ": not a method file (no '" + std::string(kMarker) +
                         "' header block; see docs/adding-a-method.md)");
    }
    const Header h{text, file, marker + std::string(kMarker).size()};
    const nlohmann::json j = parse_json(h);
    if (!j.is_object()) {
        h.fail("header", "expected a JSON object");
    }
    SsaoMethod m;
    m.name = text_field(h, j, "name", true);
    if (m.name.empty() ||
        m.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") != std::string::npos) {
        h.fail("name", "'" + m.name + "': expected lower-case letters, digits and '-'");
    }
    m.shader = shader_name;
    m.citation = text_field(h, j, "citation", true);
    m.estimates = text_field(h, j, "estimates", true);
    m.reference_channel = text_field(h, j, "reference_channel", false);
    m.samples = text_field(h, j, "samples", true);
    m.layout_name = text_field(h, j, "layout", true);
    m.layout = find_layout(m.layout_name);
    if (!m.layout) {
        std::string valid;
        for (const std::string& n : layout_names()) {
            valid += (valid.empty() ? "" : ", ") + n;
        }
        h.fail("layout", "'" + m.layout_name + "': expected one of " + valid);
    }
    if (j.contains("min_samples") &&
        (!j.at("min_samples").is_number_integer() || j.at("min_samples").get<int>() < 1 ||
         j.at("min_samples").get<int>() > kMaxSamples)) {
        h.fail("min_samples", "expected a whole number from 1 to " + std::to_string(kMaxSamples));
    }
    m.min_samples = j.value("min_samples", 1);
    m.order = j.value("order", 1000);
    for (const auto& t : j.value("tags", nlohmann::json::array())) {
        m.tags.push_back(value_text(h, t, "tags"));
    }
    for (const auto& t : j.value("compare_with", nlohmann::json::array())) {
        m.compare_with.push_back(value_text(h, t, "compare_with"));
    }
    m.oracle = text_field(h, j, "oracle", false);
    for (const auto& l : j.value("layers", nlohmann::json::array())) {
        m.layers.push_back(value_text(h, l, "layers"));
        if (m.layers.back() != "backface" && m.layers.back() != "second") {
            h.fail("layers", "'" + m.layers.back() + "': expected backface or second");
        }
    }
    if (j.contains("orientation")) {
        m.orientation = parse_orientation(h, j.at("orientation"));
    }
    if (j.contains("params") && !j.at("params").is_array()) {
        h.fail("params", "expected a list of parameters");
    }
    for (const auto& p : j.value("params", nlohmann::json::array())) {
        m.params.push_back(parse_param(h, p));
    }
    return m;
}

const SsaoMethod& load_method_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in || std::filesystem::is_directory(file)) {
        throw InputError(file.string() + ": cannot read the method file (--method-file)");
    }
    std::ostringstream text;
    text << in.rdbuf();
    const std::string shader =
        "file:" + std::filesystem::absolute(file).lexically_normal().string();
    SsaoMethod m = parse_method_file(text.str(), file.string(), shader);
    for (const SsaoMethod& known : ssao_methods()) {
        if (known.name == m.name) {
            if (known.shader == shader && shader_text(shader) == text.str()) {
                return known; // the same file given twice
            }
            throw InputError(file.string() + ": method '" + m.name +
                             "' is taken by another method (" + known.shader + ")");
        }
    }
    register_shader(shader, text.str());
    return register_ssao_method(std::move(m));
}

void load_methods(const std::vector<std::string>& files, const std::vector<std::string>& dirs) {
    for (const std::string& dir : dirs) {
        load_method_dir(dir);
    }
    for (const std::string& file : files) {
        load_method_file(file);
    }
}

const std::string& method_source_text(const SsaoMethod& method) {
    return shader_text(method.shader);
}

bool is_external_method(const SsaoMethod& method) {
    return method.shader.rfind("file:", 0) == 0;
}

std::vector<const SsaoMethod*> load_method_dir(const std::filesystem::path& dir, bool skip_known) {
    if (!std::filesystem::is_directory(dir)) {
        throw InputError(dir.string() + ": --method-dir is not a folder");
    }
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() == ".glsl") {
            files.push_back(e.path());
        }
    }
    std::sort(files.begin(), files.end());
    std::vector<const SsaoMethod*> out;
    for (const auto& f : files) {
        std::ifstream in(f);
        std::ostringstream text;
        text << in.rdbuf();
        if (!is_method_file(text.str())) { // a folder may hold the includes a method uses
            continue;
        }
        if (skip_known) {
            const SsaoMethod m = parse_method_file(text.str(), f.string(), f.string());
            if (std::any_of(ssao_methods().begin(), ssao_methods().end(),
                            [&](const SsaoMethod& k) { return k.name == m.name; })) {
                continue;
            }
        }
        out.push_back(&load_method_file(f));
    }
    return out;
}

} // namespace ssao
