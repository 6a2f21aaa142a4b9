// `ssaobench sweep` renders (or takes from the cache) each reference, renders
// each method at each sample count, scores it, and appends one CSV row per
// (scene, view, method, samples, seed) as soon as it is done; the same
// command resumes an interrupted sweep. `ssaobench check` compares a sweep's
// RMSE figures with a committed baseline and exits 1 on a regression.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "ao_reference.h"
#include "atomic_file.h"
#include "bootstrap.h"
#include "builtin/builtin_scenes.h"
#include "commands.h"
#include "compare.h"
#include "error.h"
#include "progress.h"
#include "reference_cache.h"
#include "reference_source.h"
#include "render_outputs.h"
#include "scene_library.h"
#include "ssao/registry.h"
#include "system_info.h"

namespace ssao {

namespace {

// ---- CSV ----

// Fields never hold commas or quotes except the free-text ones, which are
// quoted with inner quotes doubled.
std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) {
        return s;
    }
    std::string q = "\"";
    for (char c : s) {
        q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    }
    return q + "\"";
}

std::vector<std::string> parse_csv_line(const std::string& line) {
    std::vector<std::string> out;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            out.push_back(field);
            field.clear();
        } else {
            field += c;
        }
    }
    out.push_back(field);
    return out;
}

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    int column(const std::string& name) const {
        for (std::size_t i = 0; i < header.size(); ++i) {
            if (header[i] == name) {
                return static_cast<int>(i);
            }
        }
        return -1;
    }
};

// Reads a sweep CSV; a last line without its newline (an interrupted write)
// is ignored.
Table read_csv(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw InputError(path.string() + ": cannot open CSV");
    }
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    Table t;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        if (end == std::string::npos) {
            break; // a partial last row
        }
        std::vector<std::string> fields = parse_csv_line(text.substr(start, end - start));
        if (t.header.empty()) {
            t.header = std::move(fields);
        } else if (fields.size() == t.header.size()) {
            t.rows.push_back(std::move(fields));
        } else {
            throw InputError(path.string() + ": a row has " + std::to_string(fields.size()) +
                             " fields, the header " + std::to_string(t.header.size()));
        }
        start = end + 1;
    }
    if (t.header.empty()) {
        throw InputError(path.string() + ": no header line");
    }
    return t;
}

const std::vector<std::string> kKeyColumns = {"scene",   "view", "method",      "params",
                                              "samples", "seed", "radius_scale"};

std::string row_key(const Table& t, const std::vector<std::string>& row) {
    std::string key;
    for (const std::string& c : kKeyColumns) {
        const int i = t.column(c);
        if (i < 0) {
            throw InputError("CSV has no column '" + c + "'");
        }
        key += row[static_cast<std::size_t>(i)] + "|";
    }
    return key;
}

// ---- Sweep ----

struct SweepOptions {
    std::vector<std::string> scenes;
    std::vector<std::string> methods{"all"};
    std::vector<int> samples{16, 24, 32, 64, 128, 256};
    std::vector<double> radius_scales{1.0};
    int ref_rays = 256;
    int views = 1;
    int seeds = 1;
    std::optional<int> width;
    std::optional<int> height;
    std::vector<std::string> params; // METHOD.KEY=VALUE
    std::string gl = "auto";
    int frames = 3;
    std::string metrics = "rmse,ssim,flip,vdp";
    std::string cache_dir = default_cache_dir().string();
    std::string cards_dir = default_cards_dir().string();
    int max_rows = -1; // stop after this many new rows (tests of resuming)
    std::string out;
};

const std::vector<std::string> kColumns = {"scene",
                                           "view",
                                           "method",
                                           "params",
                                           "samples",
                                           "fetches",
                                           "seed",
                                           "radius_scale",
                                           "width",
                                           "height",
                                           "ao_radius",
                                           "ref_rays",
                                           "gbuffer_ms",
                                           "gbuffer_min_ms",
                                           "gbuffer_max_ms",
                                           "ssao_ms",
                                           "ssao_min_ms",
                                           "ssao_max_ms",
                                           "blur_ms",
                                           "blur_min_ms",
                                           "blur_max_ms",
                                           "shading_ms",
                                           "shading_min_ms",
                                           "shading_max_ms",
                                           "frame_ms",
                                           "fps",
                                           "timing_mode",
                                           "gl_renderer",
                                           "gl_version",
                                           "rmse_ao",
                                           "rmse_ao_ci_low",
                                           "rmse_ao_ci_high",
                                           "rmse_ao_blurred",
                                           "rmse_shaded",
                                           "rmse_shaded_blurred",
                                           "noise_floor",
                                           "rmse_ao_corrected",
                                           "mae_ao",
                                           "psnr_ao",
                                           "ssim_ao",
                                           "flip_ao",
                                           "vdp_mean",
                                           "vdp_share_075",
                                           "own_channel",
                                           "rmse_own",
                                           "zero_weight_samples",
                                           "worst_error",
                                           "worst_x",
                                           "worst_y",
                                           "share_over_0_1",
                                           "nonfinite",
                                           "code_version",
                                           "cpu",
                                           "isa",
                                           "embree_version"};

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::map<std::string, std::map<std::string, std::string>>
method_params(const std::vector<std::string>& items) {
    std::map<std::string, std::map<std::string, std::string>> out;
    for (const std::string& item : items) {
        const auto dot = item.find('.');
        const auto eq = item.find('=');
        if (dot == std::string::npos || eq == std::string::npos || eq < dot) {
            throw InputError("--param " + item + ": expected METHOD.KEY=VALUE");
        }
        out[item.substr(0, dot)][item.substr(dot + 1, eq - dot - 1)] = item.substr(eq + 1);
    }
    return out;
}

std::vector<const SsaoMethod*> selected_methods(const std::vector<std::string>& names) {
    std::vector<const SsaoMethod*> out;
    if (names.size() == 1 && names[0] == "all") {
        for (const SsaoMethod& m : ssao_methods()) {
            out.push_back(&m);
        }
        return out;
    }
    for (const std::string& n : names) {
        out.push_back(&find_ssao_method(n));
    }
    return out;
}

// Where the raw AO is furthest from the reference (covered pixels), the
// share of pixels off by more than 0.1, and NaN/Inf pixels (the hard-case
// table's figures).
struct WorstPixel {
    double error = 0;
    int x = 0;
    int y = 0;
    double share_over_0_1 = 0;
    std::size_t nonfinite = 0;
};

WorstPixel worst_pixel(const ImageChannels& ref, const ImageChannels& img) {
    WorstPixel w;
    const auto& mask = ref.channel("mask");
    const auto& a = ref.channel("AO");
    const auto& b = img.channel("AO");
    std::size_t covered = 0;
    std::size_t over = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (mask[i] <= 0) {
            continue;
        }
        ++covered;
        const double e = std::isfinite(b[i]) ? std::abs(double(b[i]) - a[i]) : 1.0;
        w.nonfinite += std::isfinite(b[i]) ? 0 : 1;
        over += e > 0.1;
        if (e > w.error) {
            w.error = e;
            w.x = static_cast<int>(i % static_cast<std::size_t>(ref.width));
            w.y = static_cast<int>(i / static_cast<std::size_t>(ref.width));
        }
    }
    w.share_over_0_1 = covered ? static_cast<double>(over) / static_cast<double>(covered) : 0.0;
    return w;
}

// One line per reference used (the paper's Table 1: triangles, time and
// rays per second, as recorded when the reference was rendered).
void record_reference(const std::filesystem::path& csv, const Scene& scene, const View& view,
                      const ImageChannels& ref) {
    const bool fresh = !std::filesystem::exists(csv);
    std::ofstream out(csv, std::ios::app);
    if (fresh) {
        out << "scene,view,triangles,width,height,rays,seconds,rays_per_second,embree_version,"
               "cpu\n";
    }
    const auto attr = [&](const char* key) {
        const auto it = ref.attributes.find(key);
        return it == ref.attributes.end() ? std::string() : it->second;
    };
    const std::string rays = attr("reference.rays");
    out << scene.name << "," << view.name << "," << scene.triangles.size() << "," << ref.width
        << "," << ref.height << "," << rays.substr(0, rays.find(' ')) << ","
        << attr("reference.seconds") << "," << attr("reference.rays_per_second") << ","
        << attr("embree.version") << "," << csv_field(attr("cpu.model")) << "\n";
}

struct RowScores {
    WorstPixel worst;
    metrics::CompareResult ao;
    metrics::Interval ao_interval; // 95%, block bootstrap (bootstrap.h)
    std::optional<metrics::ErrorStats> ao_blurred, shaded, shaded_blurred, own;
};

std::optional<metrics::ErrorStats> rmse_only(const ImageChannels& ref, const ImageChannels& test,
                                             const std::string& channel,
                                             const std::string& test_channel) {
    metrics::CompareOptions o;
    o.channel = channel;
    o.test_channel = test_channel;
    o.ssim = o.flip = o.vdp = false;
    return metrics::score(metrics::pair_from_images(ref, test, o, "reference", "render").pair, o)
        .rmse;
}

RowScores score_row(const ImageChannels& ref, const ImageChannels& img,
                    const std::string& metric_list, const std::string& own_channel) {
    RowScores s;
    metrics::CompareOptions o;
    metrics::parse_metric_list(metric_list, o);
    o.rmse = true;
    o.channel = "AO";
    s.worst = worst_pixel(ref, img);
    const metrics::LoadedPair loaded =
        metrics::pair_from_images(ref, img, o, "reference", "render");
    s.ao = metrics::score(loaded.pair, o);
    s.ao_interval = metrics::rmse_interval(metrics::block_errors(loaded.pair, 16));
    if (img.channels.count("AO_blurred")) {
        s.ao_blurred = rmse_only(ref, img, "AO", "AO_blurred");
    }
    // Shaded: the render's own shading of the reference AO is the reference.
    s.shaded = rmse_only(img, img, "shaded_reference", "shaded");
    if (img.channels.count("shaded_blurred.R")) {
        s.shaded_blurred = rmse_only(img, img, "shaded_reference", "shaded_blurred");
    }
    if (!own_channel.empty() && own_channel != "AO" && ref.channels.count(own_channel)) {
        s.own = rmse_only(ref, img, own_channel, "AO");
    }
    return s;
}

std::string params_text(const std::map<std::string, std::string>& p) {
    std::string out;
    for (const auto& [k, v] : p) {
        out += (out.empty() ? "" : ";") + k + "=" + v;
    }
    return out;
}

std::vector<std::string> csv_row(const Scene& scene, const View& view, const SsaoMethod& m,
                                 const RenderSettings& rs, const RenderOutput& r,
                                 const GLContext& ctx, int ref_rays, const RowScores& s,
                                 const std::string& own_channel) {
    std::map<std::string, std::string> v;
    v["scene"] = scene.name;
    v["view"] = view.name;
    v["method"] = m.name;
    v["params"] = params_text(r.params);
    v["samples"] = std::to_string(rs.samples);
    v["fetches"] = std::to_string(r.layout.fetches);
    v["seed"] = std::to_string(rs.seed);
    v["radius_scale"] = number(rs.radius_scale);
    v["width"] = std::to_string(rs.width);
    v["height"] = std::to_string(rs.height);
    v["ao_radius"] = number(scene.ao_radius_world * rs.radius_scale);
    v["ref_rays"] = std::to_string(ref_rays);
    for (const char* pass : {"gbuffer", "ssao", "blur", "shading"}) {
        const auto it = r.passes.find(pass);
        const PassTime t = it == r.passes.end() ? PassTime{} : it->second;
        v[std::string(pass) + "_ms"] = number(t.median_ms);
        v[std::string(pass) + "_min_ms"] = number(t.min_ms);
        v[std::string(pass) + "_max_ms"] = number(t.max_ms);
    }
    v["frame_ms"] = number(r.frame.median_ms);
    v["fps"] = number(r.frame.median_ms > 0 ? 1000.0 / r.frame.median_ms : 0.0);
    v["timing_mode"] = r.timing_mode;
    v["gl_renderer"] = ctx.renderer();
    v["gl_version"] = ctx.version();
    const metrics::ErrorStats& e = *s.ao.rmse;
    v["rmse_ao"] = number(e.rmse);
    v["rmse_ao_ci_low"] = number(s.ao_interval.low);
    v["rmse_ao_ci_high"] = number(s.ao_interval.high);
    v["rmse_ao_blurred"] = s.ao_blurred ? number(s.ao_blurred->rmse) : "";
    v["rmse_shaded"] = s.shaded ? number(s.shaded->rmse) : "";
    v["rmse_shaded_blurred"] = s.shaded_blurred ? number(s.shaded_blurred->rmse) : "";
    v["noise_floor"] = number(e.noise_floor);
    v["rmse_ao_corrected"] = number(e.corrected_rmse);
    v["mae_ao"] = number(e.mae);
    v["psnr_ao"] = number(e.psnr_db);
    v["ssim_ao"] = s.ao.ssim && s.ao.ssim->computed ? number(s.ao.ssim->mean) : "";
    v["flip_ao"] = s.ao.flip ? number(s.ao.flip->stats.mean) : "";
    v["vdp_mean"] = s.ao.vdp ? number(s.ao.vdp->mean) : "";
    v["vdp_share_075"] = s.ao.vdp ? number(s.ao.vdp->share_075) : "";
    v["own_channel"] = own_channel;
    v["rmse_own"] = s.own ? number(s.own->rmse) : "";
    v["zero_weight_samples"] = std::to_string(r.zero_weight_samples);
    v["worst_error"] = number(s.worst.error);
    v["worst_x"] = std::to_string(s.worst.x);
    v["worst_y"] = std::to_string(s.worst.y);
    v["share_over_0_1"] = number(s.worst.share_over_0_1);
    v["nonfinite"] = std::to_string(s.worst.nonfinite);
    v["code_version"] = code_version();
    v["cpu"] = cpu_model();
    v["isa"] = cpu_instruction_set();
    v["embree_version"] = embree_version();
    std::vector<std::string> row;
    for (const std::string& c : kColumns) {
        row.push_back(v[c]);
    }
    return row;
}

void append_row(const std::filesystem::path& csv, const std::vector<std::string>& row) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
        line += (i ? "," : "") + csv_field(row[i]);
    }
    std::ofstream out(csv, std::ios::app | std::ios::binary);
    out << line << "\n";
    out.flush();
    if (!out) {
        throw std::runtime_error(csv.string() + ": cannot append a row");
    }
}

// Drops a partial last line (a write interrupted mid-row) and writes the
// header into a new file.
std::set<std::string> prepare_csv(const std::filesystem::path& csv) {
    std::set<std::string> done;
    if (std::filesystem::exists(csv)) {
        std::ifstream in(csv, std::ios::binary);
        std::string text((std::istreambuf_iterator<char>(in)), {});
        in.close();
        if (!text.empty() && text.back() != '\n') {
            text.resize(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
            write_atomically(csv, [&](const std::filesystem::path& tmp) {
                std::ofstream(tmp, std::ios::binary) << text;
            });
        }
        if (!text.empty()) {
            const Table t = read_csv(csv);
            if (t.header != kColumns) {
                throw InputError(csv.string() + ": its columns differ from this version's; "
                                                "sweep into a new folder");
            }
            for (const auto& row : t.rows) {
                done.insert(row_key(t, row));
            }
            return done;
        }
    }
    append_row(csv, kColumns);
    return done;
}

void run_sweep(const SweepOptions& o) {
    if (o.scenes.empty()) {
        throw InputError("--scenes: at least one scene");
    }
    const std::vector<const SsaoMethod*> methods = selected_methods(o.methods);
    const auto params = method_params(o.params);
    for (const auto& [name, p] : params) {
        find_ssao_method(name);
    }
    for (int n : o.samples) {
        if (n < 1 || n > kMaxSamples) {
            throw InputError("--samples " + std::to_string(n) + ": expected 1 to " +
                             std::to_string(kMaxSamples) + " depth fetches per pixel");
        }
    }
    for (const SsaoMethod* m : methods) {
        for (int n : o.samples) {
            if (n >= m->min_samples) {
                resolve_params(*m, n,
                               params.count(m->name) ? params.at(m->name)
                                                     : std::map<std::string, std::string>{});
            }
        }
    }
    for (double k : o.radius_scales) {
        if (!(k > 0) || !std::isfinite(k)) {
            throw InputError("--radius-scale " + number(k) + ": expected positive scales");
        }
    }
    if (o.views < 1 || o.seeds < 1 || o.frames < 1) {
        throw InputError("--views, --seeds and --frames must be at least 1");
    }
    metrics::CompareOptions check_list;
    metrics::parse_metric_list(o.metrics, check_list);
    std::vector<SceneCard> cards; // all resolved before anything is written
    for (const std::string& scene_name : o.scenes) {
        cards.push_back(resolve_scene_card(scene_name, o.cards_dir));
    }
    const std::filesystem::path out(o.out);
    std::filesystem::create_directories(out / "rows");
    const std::filesystem::path csv = out / "sweep.csv";
    std::set<std::string> done = prepare_csv(csv);
    const auto context = GLContext::create(parse_gl_backend(o.gl));
    int new_rows = 0;
    // Rows to do, for the progress bar and its estimate of the time left.
    std::size_t planned = 0;
    for (const SceneCard& card : cards) {
        const std::size_t views =
            std::min<std::size_t>(static_cast<std::size_t>(o.views), card.views.size());
        for (const SsaoMethod* m : methods) {
            for (int n : o.samples) {
                planned += n >= m->min_samples
                               ? views * static_cast<std::size_t>(o.seeds) * o.radius_scales.size()
                               : 0;
            }
        }
    }
    planned = planned > done.size() ? planned - done.size() : 0;
    ProgressBar bar("sweep");
    for (const SceneCard& card : cards) {
        const Scene scene = load_scene(card);
        Renderer renderer(*context, scene);
        for (const double radius_scale : o.radius_scales) {
            ReferenceSettings rs;
            rs.width = o.width.value_or(card.resolution.x);
            rs.height = o.height.value_or(card.resolution.y);
            rs.rays = o.ref_rays;
            rs.ao_radius_world = scene.ao_radius_world * radius_scale;
            rs.obscurance = std::any_of(methods.begin(), methods.end(), [](const SsaoMethod* m) {
                return m->reference_channel.rfind("obscurance", 0) == 0;
            });
            validate(rs);
            ReferenceSource references(card, scene, rs, o.cache_dir, 0);
            const int views = std::min<int>(o.views, static_cast<int>(scene.views.size()));
            for (int vi = 0; vi < views; ++vi) {
                const View& view = scene.views[static_cast<std::size_t>(vi)];
                std::optional<ImageChannels> reference;
                for (const SsaoMethod* m : methods) {
                    for (int n : o.samples) {
                        if (n < m->min_samples) {
                            continue;
                        }
                        for (int seed = 0; seed < o.seeds; ++seed) {
                            RenderSettings s;
                            s.width = rs.width;
                            s.height = rs.height;
                            s.method = m->name;
                            s.samples = n;
                            s.seed = static_cast<std::uint32_t>(seed);
                            s.params = params.count(m->name) ? params.at(m->name)
                                                             : std::map<std::string, std::string>{};
                            s.timed_frames = o.frames;
                            s.radius_scale = radius_scale;
                            const std::string key =
                                scene.name + "|" + view.name + "|" + m->name + "|" +
                                params_text(resolve_params(*m, n, s.params)) + "|" +
                                std::to_string(n) + "|" + std::to_string(seed) + "|" +
                                number(radius_scale) + "|";
                            if (done.count(key)) {
                                continue;
                            }
                            if (o.max_rows >= 0 && new_rows >= o.max_rows) {
                                std::cout << "sweep: stopped after " << new_rows
                                          << " new rows (--max-rows)\n";
                                return;
                            }
                            if (!reference) {
                                reference = references.get(view).image;
                                record_reference(out / "references.csv", scene, view, *reference);
                                // The reference's picture, for the report.
                                std::filesystem::create_directories(out / "references");
                                write_png_grey(out / "references" /
                                                   (scene.name + "-" + view.name + "-r" +
                                                    number(radius_scale) + ".png"),
                                               reference->channel("AO"), reference->width,
                                               reference->height, &reference->channel("mask"));
                            }
                            const RenderOutput r =
                                renderer.render(view, s, &reference->channel("AO"));
                            const std::string own = estimated_channel(*m, r.params);
                            const RowScores scores = score_row(*reference, r.image, o.metrics, own);
                            const std::string dir_name = scene.name + "-" + view.name + "-" +
                                                         m->name + "-N" + std::to_string(n) + "-s" +
                                                         std::to_string(seed) + "-r" +
                                                         number(radius_scale);
                            write_render_outputs(
                                out / "rows" / dir_name, r,
                                describe_render(s, r, *context, *m, scene, view, "cache"));
                            append_row(csv, csv_row(scene, view, *m, s, r, *context, o.ref_rays,
                                                    scores, own));
                            done.insert(key);
                            ++new_rows;
                            bar.update(planned ? std::min(1.0, static_cast<double>(new_rows) /
                                                                   static_cast<double>(planned))
                                               : 1.0);
                            std::printf("%-16s %-6s %-16s N=%-4d seed %d: RMSE %.5f (blurred %s), "
                                        "frame %.1f ms\n",
                                        scene.name.c_str(), view.name.c_str(), m->name.c_str(), n,
                                        seed, scores.ao.rmse->rmse,
                                        scores.ao_blurred ? number(scores.ao_blurred->rmse).c_str()
                                                          : "-",
                                        r.frame.median_ms);
                            std::fflush(stdout);
                        }
                    }
                }
            }
        }
    }
    std::cout << "sweep: " << new_rows << " new rows, " << done.size() << " in " << csv.string()
              << "\n";
}

// ---- Reproduce ----

struct ReproduceOptions {
    bool quick = false;
    std::vector<std::string> scenes; // default: the built-ins, and the cards whose models exist
    std::vector<int> samples;        // default: 16 to 256 (quick: 16, 24, 32)
    std::optional<int> size;         // default: the cards' (quick: 256)
    std::string gl = "auto";
    std::string cache_dir = default_cache_dir().string();
    std::string out;
};

#ifndef SSAOBENCH_SOURCE_DIR
#define SSAOBENCH_SOURCE_DIR "."
#endif

void run_reproduce(const ReproduceOptions& o) {
    SweepOptions s;
    s.out = o.out;
    s.gl = o.gl;
    s.cache_dir = o.cache_dir;
    s.scenes = o.scenes;
    if (s.scenes.empty()) {
        for (const BuiltinScene& b : builtin_scenes()) {
            s.scenes.push_back(b.name);
        }
        if (!o.quick) {
            for (const auto& path : list_cards(s.cards_dir)) {
                const SceneCard card = read_scene_card(path);
                if (!card.model || std::filesystem::exists(*card.model)) {
                    s.scenes.push_back(path.string());
                } else {
                    std::cout << "reproduce: skipping " << card.name << " (" << card.model->string()
                              << " is absent)\n";
                }
            }
        }
    }
    s.samples = !o.samples.empty() ? o.samples
                : o.quick          ? std::vector<int>{16, 24, 32}
                                   : std::vector<int>{16, 24, 32, 64, 128, 256};
    if (o.size || o.quick) {
        s.width = s.height = o.size.value_or(256);
    }
    s.frames = o.quick ? 3 : 5;
    run_sweep(s);
    const std::filesystem::path scripts = std::filesystem::path(SSAOBENCH_SOURCE_DIR) / "scripts";
    const std::string report = "MPLBACKEND=Agg /usr/bin/python3 '" +
                               (scripts / "report.py").string() + "' '" + o.out + "' --samples 24";
    std::cout.flush();
    if (std::system(report.c_str()) != 0) {
        throw std::runtime_error("the report failed; it needs Debian's python3-matplotlib. Run: " +
                                 report);
    }
    std::cout << "reproduce: " << (std::filesystem::path(o.out) / "report.html").string() << "\n";
}

// ---- Check ----

struct CheckOptions {
    std::string baseline;
    std::string dir;
    double abs_tolerance = 1e-4;
    double rel_tolerance = 0.01;
    bool allow_missing = false;
    bool update = false;
};

const std::vector<std::string> kCheckedColumns = {"rmse_ao", "rmse_ao_blurred", "rmse_shaded",
                                                  "rmse_shaded_blurred"};

int run_check(const CheckOptions& o) {
    const std::filesystem::path current_csv = std::filesystem::path(o.dir) / "sweep.csv";
    const Table current = read_csv(current_csv);
    if (o.update) {
        write_atomically(o.baseline, [&](const std::filesystem::path& tmp) {
            std::filesystem::copy_file(current_csv, tmp,
                                       std::filesystem::copy_options::overwrite_existing);
        });
        std::cout << "check: baseline " << o.baseline << " rewritten from " << current_csv.string()
                  << " (" << current.rows.size() << " rows)\n";
        return 0;
    }
    const Table base = read_csv(o.baseline);
    std::map<std::string, const std::vector<std::string>*> base_rows;
    for (const auto& row : base.rows) {
        base_rows[row_key(base, row)] = &row;
    }
    int worse = 0;
    int missing = 0;
    std::set<std::string> seen;
    std::printf("%-60s %-20s %12s %12s %10s\n", "row (scene|view|method|params|samples|seed)",
                "column", "baseline", "now", "tolerance");
    for (const auto& row : current.rows) {
        const std::string key = row_key(current, row);
        seen.insert(key);
        const auto it = base_rows.find(key);
        if (it == base_rows.end()) {
            std::printf("%-60s %-20s\n", key.c_str(), "missing in baseline");
            ++missing;
            continue;
        }
        for (const std::string& c : kCheckedColumns) {
            const int bi = base.column(c);
            const int ci = current.column(c);
            if (bi < 0 || ci < 0) {
                throw InputError("column '" + c + "' is missing from a CSV");
            }
            const std::string& b = (*it->second)[static_cast<std::size_t>(bi)];
            const std::string& n = row[static_cast<std::size_t>(ci)];
            if (b.empty() && n.empty()) {
                continue;
            }
            const double bv = b.empty() ? 0 : std::stod(b);
            const double nv = n.empty() ? 1e30 : std::stod(n);
            const double tol = std::max(o.abs_tolerance, o.rel_tolerance * bv);
            if (!(nv <= bv + tol)) {
                std::printf("%-60s %-20s %12.6g %12.6g %10.3g\n", key.c_str(), c.c_str(), bv, nv,
                            tol);
                ++worse;
            }
        }
    }
    for (const auto& [key, row] : base_rows) {
        if (!seen.count(key)) {
            std::printf("%-60s %-20s\n", key.c_str(), "missing in this run");
            ++missing;
        }
    }
    std::printf("check: %zu rows, %d worse than the baseline by more than max(%g, %g x baseline), "
                "%d missing%s\n",
                current.rows.size(), worse, o.abs_tolerance, o.rel_tolerance, missing,
                o.allow_missing ? " (allowed)" : "");
    return worse > 0 || (missing > 0 && !o.allow_missing) ? 1 : 0;
}

} // namespace

Subcommand add_sweep_command(CLI::App& app) {
    auto o = std::make_shared<SweepOptions>();
    CLI::App* sub =
        app.add_subcommand("sweep", "Render and score every method at every sample "
                                    "count; one CSV row each; resumes where it stopped");
    sub->add_option("--scenes", o->scenes, "Scenes (built-in names, card names or paths)")
        ->required()
        ->delimiter(',');
    sub->add_option("--methods", o->methods, "Methods, or 'all'")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--samples", o->samples, "Sample counts")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--ref-rays", o->ref_rays, "Reference rays per pixel")->capture_default_str();
    sub->add_option("--radius-scale", o->radius_scales,
                    "AO radius scales (times each card's radius): sensitivity to the radius")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--views", o->views, "Views per scene (the first K)")->capture_default_str();
    sub->add_option("--seeds", o->seeds, "Seeds per (method, samples)")->capture_default_str();
    sub->add_option("--width", o->width, "Image width (default: each card's)");
    sub->add_option("--height", o->height, "Image height (default: each card's)");
    sub->add_option("--param", o->params, "METHOD.KEY=VALUE (repeatable)");
    sub->add_option("--gl", o->gl, "GL platform: auto, egl or osmesa")->capture_default_str();
    sub->add_option("--frames", o->frames, "Timed frames per row")->capture_default_str();
    sub->add_option("--metrics", o->metrics, "Metrics on the AO term")->capture_default_str();
    sub->add_option("--cache", o->cache_dir, "Reference cache folder")->capture_default_str();
    sub->add_option("--cards", o->cards_dir, "Folder of scene cards")->capture_default_str();
    sub->add_option("--max-rows", o->max_rows, "Stop after this many new rows (tests)");
    sub->add_option("--out", o->out, "Output folder (sweep.csv, rows/)")->required();
    return {sub, [o] { run_sweep(*o); }};
}

Subcommand add_reproduce_command(CLI::App& app) {
    auto o = std::make_shared<ReproduceOptions>();
    CLI::App* sub = app.add_subcommand(
        "reproduce", "Sweep every method over the scenes it can find and write DIR/report.html and "
                     "DIR/report.md with the paper's figures (the parts done so far)");
    sub->add_flag("--quick", o->quick,
                  "Built-in scenes only, 16/24/32 samples at 256 x 256 (a few minutes)");
    sub->add_option("--scenes", o->scenes, "Scenes (default: built-ins and the present cards)")
        ->delimiter(',');
    sub->add_option("--samples", o->samples, "Sample counts (default by mode)")->delimiter(',');
    sub->add_option("--size", o->size, "Image width and height (default by mode)");
    sub->add_option("--gl", o->gl, "GL platform: auto, egl or osmesa")->capture_default_str();
    sub->add_option("--cache", o->cache_dir, "Reference cache folder")->capture_default_str();
    sub->add_option("--out", o->out, "Output folder")->required();
    return {sub, [o] { run_reproduce(*o); }};
}

Subcommand add_check_command(CLI::App& app) {
    auto o = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand(
        "check", "Compare a sweep's RMSE figures with a baseline CSV; exit 1 when any is worse by "
                 "more than max(abs, rel x baseline) or a row is missing");
    sub->add_option("--baseline", o->baseline, "Baseline CSV (results/baselines/NAME.csv)")
        ->required();
    sub->add_option("dir", o->dir, "Sweep folder (holding sweep.csv)")->required();
    sub->add_option("--abs-tolerance", o->abs_tolerance, "Absolute RMSE tolerance")
        ->capture_default_str();
    sub->add_option("--rel-tolerance", o->rel_tolerance, "Relative RMSE tolerance")
        ->capture_default_str();
    sub->add_flag("--allow-missing", o->allow_missing, "Rows missing on either side do not fail");
    sub->add_flag("--update", o->update, "Rewrite the baseline from this sweep (atomically)");
    return {sub, [o] {
                const int rc = run_check(*o);
                if (rc != 0) {
                    std::exit(rc);
                }
            }};
}

} // namespace ssao
