// One reference/test pair scored by every metric, its JSON, table and maps.
#include "bench/metrics/compare.h"
#include "common/stage_profile.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "bench/metrics/colour_map.h"
#include "bench/metrics/image_io.h"
#include "common/error.h"

namespace ssao::metrics {

namespace {

bool has(const ImageChannels& image, const std::string& name) {
    return image.channels.count(name) != 0;
}

std::string channel_list(const ImageChannels& image) {
    std::string out;
    int shown = 0;
    for (const auto& [name, data] : image.channels) {
        if (shown++ == 24) {
            out += ", ...";
            break;
        }
        out += (out.empty() ? "" : ", ") + name;
    }
    return out.empty() ? "none" : out;
}

struct Chosen {
    std::vector<std::string> names;
    std::string description;
};

Chosen choose_channels(const ImageChannels& image, const std::string& name,
                       const std::string& file) {
    if (image.attributes.count("ssaobench.file_encoding")) {
        return {{"R", "G", "B"}, "R/G/B"};
    }
    if (has(image, name)) {
        return {{name}, name};
    }
    if (has(image, name + ".R") && has(image, name + ".G") && has(image, name + ".B")) {
        return {{name + ".R", name + ".G", name + ".B"}, name + ".R/G/B"};
    }
    if (name == "shaded" && has(image, "R") && has(image, "G") && has(image, "B")) {
        return {{"R", "G", "B"}, "R/G/B"};
    }
    throw InputError(file + ": no channel '" + name + "' (nor an RGB layer " + name +
                     ".R/G/B); its channels: " + channel_list(image));
}

Planes planes_of(const ImageChannels& image, const std::vector<std::string>& names) {
    Planes p;
    p.width = image.width;
    p.height = image.height;
    for (const std::string& n : names) {
        p.c.push_back(image.channel(n));
    }
    return p;
}

std::string file_kind(const ImageChannels& image) {
    const std::string encoding = image.attribute("ssaobench.file_encoding");
    return encoding.empty() ? "exr" : encoding;
}

nlohmann::json number(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string fixed(double v, int digits = 6) {
    if (std::isinf(v)) {
        return v > 0 ? "inf" : "-inf";
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

} // namespace

void parse_metric_list(const std::string& list, CompareOptions& o) {
    o.rmse = o.ssim = o.flip = o.vdp = false;
    std::stringstream in(list);
    std::string item;
    int count = 0;
    while (std::getline(in, item, ',')) {
        ++count;
        if (item == "rmse") {
            o.rmse = true;
        } else if (item == "ssim") {
            o.ssim = true;
        } else if (item == "flip") {
            o.flip = true;
        } else if (item == "vdp") {
            o.vdp = true;
        } else if (item == "all") {
            o.rmse = o.ssim = o.flip = o.vdp = true;
        } else {
            throw InputError("--metrics: unknown metric '" + item +
                             "' (expected a comma-separated list of rmse, ssim, flip, vdp)");
        }
    }
    if (count == 0) {
        throw InputError("--metrics: empty list (expected rmse, ssim, flip, vdp)");
    }
}

LoadedPair pair_from_images(const ImageChannels& reference, const ImageChannels& test,
                            const CompareOptions& o, const std::string& reference_name,
                            const std::string& test_name) {
    const std::string ref_kind = file_kind(reference);
    const std::string test_kind = file_kind(test);
    if ((ref_kind == "srgb") != (test_kind == "srgb")) {
        throw InputError("cannot compare " + reference_name + " (" + ref_kind + ") with " +
                         test_name + " (" + test_kind +
                         "): both must be 8/16-bit display images, or both float images");
    }
    const std::string test_channel = o.test_channel.empty() ? o.channel : o.test_channel;
    const Chosen rc = choose_channels(reference, o.channel, reference_name);
    const Chosen tc = choose_channels(test, test_channel, test_name);
    if (rc.names.size() != tc.names.size()) {
        throw InputError("channel mismatch: " + reference_name + " '" + rc.description + "' has " +
                         std::to_string(rc.names.size()) + " channel(s), " + test_name + " '" +
                         tc.description + "' has " + std::to_string(tc.names.size()));
    }
    const Encoding encoding = ref_kind == "srgb"     ? Encoding::SrgbRgb
                              : rc.names.size() == 1 ? Encoding::LinearGrey
                                                     : Encoding::LinearHdr;
    LoadedPair loaded;
    loaded.reference_channel = rc.description;
    loaded.test_channel = tc.description;
    const std::vector<float>* mask = nullptr;
    if (has(reference, "mask")) {
        mask = &reference.channel("mask");
        loaded.has_mask = true;
    }
    const std::vector<float>* se = nullptr;
    if (encoding == Encoding::LinearGrey && has(reference, o.channel + "_se")) {
        se = &reference.channel(o.channel + "_se");
        loaded.noise_channel = o.channel + "_se";
    }
    loaded.pair = make_pair(encoding, planes_of(reference, rc.names), planes_of(test, tc.names),
                            mask, se, reference_name, test_name);
    return loaded;
}

LoadedPair load_pair(const std::filesystem::path& reference, const std::filesystem::path& test,
                     const CompareOptions& options) {
    const ImageChannels ref = read_image(reference);
    const ImageChannels tst = read_image(test);
    return pair_from_images(ref, tst, options, reference.string(), test.string());
}

CompareResult score(const Pair& pair, const CompareOptions& o) {
    if (!(o.ppd > 0) || !std::isfinite(o.ppd)) {
        throw InputError("--ppd: expected a finite number of pixels per degree > 0, got " +
                         fixed(o.ppd));
    }
    CompareResult r;
    if (o.rmse) {
        const profile::Scope stage("score: RMSE, MAE, noise floor");
        r.rmse = error_stats(pair);
    }
    if (o.ssim) {
        const profile::Scope stage("score: SSIM");
        r.ssim = ssim(pair);
        if (!r.ssim->computed) {
            r.notes.push_back("SSIM not computed: " + r.ssim->note);
        }
    }
    if (o.flip) {
        FlipOptions fo;
        fo.ppd = o.ppd;
        const profile::Scope stage("score: FLIP");
        r.flip = flip(pair, fo);
    }
    if (o.vdp) {
        if (std::min(pair.reference.width, pair.reference.height) < 8) {
            r.notes.push_back("VDP-style not computed: the image is smaller than 8x8 pixels");
        } else {
            VdpOptions vo;
            vo.ppd = o.ppd;
            const profile::Scope stage("score: VDP-style");
            r.vdp = vdp_style(pair, vo);
        }
    }
    return r;
}

namespace {

// Each metric's part of compare's JSON.
nlohmann::json rmse_json(const ErrorStats& e, const LoadedPair& loaded) {
    nlohmann::json m = {{"RMSE", e.rmse},
                        {"MAE", e.mae},
                        {"MSE", e.mse},
                        {"PSNR_dB", number(e.psnr_db)},
                        {"PSNR_on", e.psnr_on},
                        {"nonfinite_scored_as", e.worst_error},
                        {"pooled_pixels", e.pooled},
                        {"left_out_pixels", e.left_out},
                        {"nonfinite_test_pixels", e.nonfinite_test}};
    if (std::isinf(e.psnr_db)) {
        m["PSNR_note"] = "identical images: infinite";
    }
    if (e.has_noise_floor) {
        m["noise_channel"] = loaded.noise_channel;
        m["reference_noise_floor"] = e.noise_floor;
        m["mean_reference_variance"] = e.mean_reference_variance;
        m["corrected_RMSE"] = e.corrected_rmse;
    }
    return m;
}

nlohmann::json ssim_json(const SsimResult& s) {
    nlohmann::json m = {{"computed", s.computed},
                        {"pooled_pixels", s.pooled},
                        {"left_out_mask", s.left_out_mask},
                        {"left_out_border", s.left_out_border},
                        {"nonfinite_test_pixels", s.nonfinite_test},
                        {"window", "11x11 Gaussian, sigma 1.5; K1 0.01, K2 0.03, range 1"}};
    if (s.computed) {
        m["SSIM"] = s.mean;
    } else {
        m["note"] = s.note;
    }
    return m;
}

nlohmann::json flip_json(const FlipResult& f) {
    nlohmann::json m = {{"mode", f.mode},
                        {"ppd", f.ppd},
                        {"mean", f.stats.mean},
                        {"weighted_median", f.stats.weighted_median},
                        {"q1_weighted", f.stats.q1},
                        {"q3_weighted", f.stats.q3},
                        {"min", f.stats.min},
                        {"max", f.stats.max},
                        {"histogram_weighted_per_megapixel", f.stats.histogram},
                        {"pooled_pixels", f.stats.pooled},
                        {"left_out_pixels", f.left_out},
                        {"nonfinite_test_pixels", f.nonfinite_test}};
    if (f.hdr) {
        m["tone_mapper"] = tone_mapper_name(f.tone_mapper);
        m["start_exposure"] = f.hdr->start;
        m["stop_exposure"] = f.hdr->stop;
        m["exposures"] = f.hdr->exposures;
        m["replaced_nonfinite_pixels"] = {{"reference", f.hdr->replaced_nonfinite[0]},
                                          {"test", f.hdr->replaced_nonfinite[1]}};
        m["clamped_negative_pixels"] = {{"reference", f.hdr->clamped_negative[0]},
                                        {"test", f.hdr->clamped_negative[1]}};
        m["rules_applied"] = f.hdr->rules;
    }
    return m;
}

nlohmann::json vdp_json(const VdpResult& v, const CompareOptions& o) {
    const VdpOptions defaults;
    return {{"mean_P", v.mean},
            {"share_P_ge_0.75", v.share_075},
            {"max_P", v.max},
            {"pooled_pixels", v.pooled},
            {"left_out_mask", v.left_out_mask},
            {"left_out_nonfinite", v.left_out_nonfinite},
            {"clamped_luminance_pixels", v.clamped_luminance},
            {"clamped_display_pixels", v.clamped_display},
            {"bands", v.bands},
            {"luminance_model", v.luminance_model},
            {"scale_k", v.scale_k},
            {"notes", v.notes},
            {"parameters",
             {{"ppd", o.ppd},
              {"adaptation_cd_m2", defaults.adaptation_cd_m2},
              {"display_peak_cd_m2", defaults.display_peak_cd_m2},
              {"display_black_cd_m2", defaults.display_black_cd_m2},
              {"masking_slope", defaults.masking_slope},
              {"beta", defaults.beta},
              {"csf_peak_sensitivity", defaults.peak_sensitivity}}}};
}

} // namespace

nlohmann::json to_json(const LoadedPair& loaded, const CompareResult& r, const CompareOptions& o) {
    const Pair& p = loaded.pair;
    nlohmann::json j;
    j["reference_channel"] = loaded.reference_channel;
    j["test_channel"] = loaded.test_channel;
    j["encoding"] = encoding_name(p.encoding);
    j["width"] = p.reference.width;
    j["height"] = p.reference.height;
    j["pixels"] = p.reference.pixel_count();
    j["coverage"] = loaded.has_mask ? "the reference's mask channel" : "whole frame (no mask)";
    j["pooled_pixels"] = p.pooled();
    j["left_out_pixels"] = p.left_out;
    j["nonfinite_test_pixels"] = p.nonfinite_test;
    j["ppd"] = o.ppd;
    if (r.rmse) {
        j["rmse"] = rmse_json(*r.rmse, loaded);
    }
    if (r.ssim) {
        j["ssim"] = ssim_json(*r.ssim);
    }
    if (r.flip) {
        j["flip"] = flip_json(*r.flip);
    }
    if (r.vdp) {
        j["vdp_style"] = vdp_json(*r.vdp, o);
    }
    j["notes"] = r.notes;
    return j;
}

std::string to_table(const LoadedPair& loaded, const CompareResult& r, const CompareOptions& o) {
    const Pair& p = loaded.pair;
    std::ostringstream out;
    out << "channel " << loaded.reference_channel << " (reference) against " << loaded.test_channel
        << " (test): " << p.reference.width << "x" << p.reference.height << ", "
        << encoding_name(p.encoding) << "\n";
    out << "pixels pooled: " << p.pooled() << " of " << p.reference.pixel_count() << " ("
        << p.left_out << " left out: "
        << (loaded.has_mask ? "outside the reference's mask" : "no mask, whole frame") << ")\n";
    out << "non-finite (NaN/Inf) test pixels: " << p.nonfinite_test;
    if (p.nonfinite_test > 0) {
        out << " (RMSE/MAE score each as the worst error, "
            << (r.rmse ? fixed(r.rmse->worst_error) : std::string("1"))
            << "; FLIP and VDP-style treat them as their specs say)";
    }
    out << "\n";
    auto row = [&](const std::string& name, const std::string& value) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "  %-44s %s\n", name.c_str(), value.c_str());
        out << buf;
    };
    if (r.rmse) {
        const ErrorStats& e = *r.rmse;
        const bool hdr = p.encoding == Encoding::LinearHdr;
        row(hdr ? "RMSE (linear HDR)" : "RMSE", fixed(e.rmse));
        row(hdr ? "MAE (linear HDR)" : "MAE", fixed(e.mae));
        row("PSNR dB (" + e.psnr_on + ")", fixed(e.psnr_db, 3));
        if (e.has_noise_floor) {
            row("reference noise floor (" + loaded.noise_channel + ")", fixed(e.noise_floor));
            row("corrected RMSE", fixed(e.corrected_rmse));
        } else {
            row("reference noise floor", "n/a (no standard-error channel)");
        }
    }
    if (r.ssim && r.ssim->computed) {
        row("SSIM (mean)", fixed(r.ssim->mean));
    }
    if (r.flip) {
        const FlipResult& f = *r.flip;
        char ppd[32];
        std::snprintf(ppd, sizeof ppd, "%.3g", o.ppd);
        row(f.mode + " mean (" + ppd + " ppd)", fixed(f.stats.mean));
        row(f.mode + " weighted median", fixed(f.stats.weighted_median));
        row(f.mode + " quartiles (weighted)", fixed(f.stats.q1) + ", " + fixed(f.stats.q3));
        row(f.mode + " min, max", fixed(f.stats.min) + ", " + fixed(f.stats.max));
        if (f.hdr) {
            row("HDR-FLIP exposures (" + std::string(tone_mapper_name(f.tone_mapper)) + ")",
                std::to_string(f.hdr->exposures) + " from " + fixed(f.hdr->start, 4) + " to " +
                    fixed(f.hdr->stop, 4));
            for (const std::string& rule : f.hdr->rules) {
                row("HDR-FLIP rule applied", rule);
            }
        }
    }
    if (r.vdp) {
        const VdpResult& v = *r.vdp;
        row("VDP-style mean P", fixed(v.mean));
        row("VDP-style share P >= 0.75", fixed(v.share_075));
        row("VDP-style max P", fixed(v.max));
        if (v.clamped_luminance + v.clamped_display > 0) {
            row("VDP-style clamped pixels", std::to_string(v.clamped_luminance) + " luminance, " +
                                                std::to_string(v.clamped_display) +
                                                " display range");
        }
    }
    for (const std::string& n : r.notes) {
        out << "note: " << n << "\n";
    }
    return out.str();
}

std::vector<std::filesystem::path> write_maps(const LoadedPair& loaded, const CompareResult& r,
                                              const std::filesystem::path& dir,
                                              std::vector<std::string>& notes, bool with_exr) {
    const Pair& p = loaded.pair;
    std::filesystem::create_directories(dir);
    std::vector<std::filesystem::path> written;
    ImageChannels exr(p.reference.width, p.reference.height);
    exr.attributes["ssaobench.kind"] = "metric maps";
    exr.attributes["ssaobench.channel"] = loaded.reference_channel + " vs " + loaded.test_channel;
    {
        std::vector<float>& e = exr.add_channel("abs_error");
        for (std::size_t i = 0; i < e.size(); ++i) {
            double s = 0;
            for (std::size_t c = 0; c < p.reference.c.size(); ++c) {
                s += std::abs(static_cast<double>(p.test.c[c][i]) - p.reference.c[c][i]);
            }
            const double v = s / static_cast<double>(p.reference.c.size());
            e[i] = std::isfinite(v) ? static_cast<float>(v) : 1.0f; // NaN/Inf: worst (shown 1)
        }
    }
    auto colour_map = [&](const std::string& name) -> std::optional<ColourMap> {
        std::optional<ColourMap> m = find_colour_map(name);
        if (!m) {
            notes.push_back("colour table " + colour_map_path(name).string() + " not found: the " +
                            name + " picture is written in grey");
        }
        return m;
    };
    if (r.flip) {
        const std::optional<ColourMap> magma = colour_map("magma");
        const std::filesystem::path png = dir / "flip.png";
        write_png_rgb8(png, colour_mapped(r.flip->error, magma ? &*magma : nullptr),
                       p.reference.width, p.reference.height);
        written.push_back(png);
        exr.channels["FLIP"] = r.flip->error;
        if (!r.flip->exposure.empty()) {
            const std::optional<ColourMap> viridis = colour_map("viridis");
            const std::filesystem::path e = dir / "flip_exposure.png";
            write_png_rgb8(e, colour_mapped(r.flip->exposure, viridis ? &*viridis : nullptr),
                           p.reference.width, p.reference.height);
            written.push_back(e);
            exr.channels["FLIP_exposure"] = r.flip->exposure;
        }
    }
    if (r.ssim && r.ssim->computed) {
        std::vector<std::uint8_t> grey(r.ssim->map.size());
        for (std::size_t i = 0; i < grey.size(); ++i) {
            const float s = r.ssim->map[i];
            grey[i] = static_cast<std::uint8_t>(
                static_cast<int>(255.0f * (s > 0.0f ? std::min(s, 1.0f) : 0.0f) + 0.5f));
        }
        const std::filesystem::path png = dir / "ssim.png";
        write_png_grey8(png, grey, p.reference.width, p.reference.height);
        written.push_back(png);
        exr.channels["SSIM"] = r.ssim->map;
    }
    if (r.vdp) {
        int w = 0, h = 0;
        const std::vector<std::uint8_t> picture = vdp_style_picture(p, *r.vdp, w, h);
        const std::filesystem::path png = dir / "vdp_style.png";
        write_png_rgb8(png, picture, w, h);
        written.push_back(png);
        exr.channels["VDP_style_P"] = r.vdp->probability;
    }
    if (with_exr) {
        const std::filesystem::path exr_path = dir / "maps.exr";
        write_exr(exr, exr_path);
        written.push_back(exr_path);
    }
    return written;
}

} // namespace ssao::metrics
