#include "bench/sweep/row_scores.h"

#include <cmath>
#include <fstream>

#include "bench/folder/csv.h"
#include "bench/metrics/metric_unit.h"
#include "common/error.h"
#include "common/stage_profile.h"

namespace ssao {

namespace {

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

Scored rmse_only(const ImageChannels& ref, const ImageChannels& test, const std::string& channel,
                 const std::string& test_channel) {
    metrics::CompareOptions o;
    o.channel = channel;
    o.test_channel = test_channel;
    o.metrics = {"rmse"};
    const metrics::Pair pair = metrics::pair_from_images(ref, test, o, "reference", "render").pair;
    const metrics::ErrorStats stats = *metrics::score(pair, o).rmse;
    const profile::Scope stage("score: bootstrap intervals");
    return {stats, metrics::rmse_interval(
                       metrics::block_errors(pair, metrics::kBootstrapBlock, stats.worst_error))};
}

void put_scored(std::map<std::string, std::string>& v, const std::string& column,
                const std::optional<Scored>& e) {
    v[column] = e ? csv_number(e->stats.rmse) : "";
    v[column + "_ci_low"] = e ? csv_number(e->interval.low) : "";
    v[column + "_ci_high"] = e ? csv_number(e->interval.high) : "";
}

} // namespace

// Bias and variance of the raw AO against the cosine reference, with the
// variant's limit render (bias_variance.h).
metrics::BiasVariance split_against_limit(const ImageChannels& ref, const ImageChannels& img,
                                          int samples, const ImageChannels& limit,
                                          int limit_samples) {
    const std::vector<float>& se = ref.channel("AO_se");
    std::vector<float> variance(se.size());
    std::vector<std::uint8_t> covered(se.size());
    for (std::size_t i = 0; i < se.size(); ++i) {
        variance[i] = se[i] * se[i];
        covered[i] = ref.channel("mask")[i] > 0 ? 1 : 0;
    }
    metrics::BiasVarianceInput in;
    in.renders = {&img.channel("AO")};
    in.samples = samples;
    in.limit = &limit.channel("AO");
    in.limit_samples = limit_samples;
    in.reference = &ref.channel("AO");
    in.reference_variance = &variance;
    in.covered = &covered;
    return metrics::split_bias_variance(in);
}

// `shading` holds the shading of the reference AO (the row's image itself, or
// its view's image from DIR/views/).
RowScores score_images(const ImageChannels& ref, const ImageChannels& img,
                       const ImageChannels& shading, const std::string& metric_list,
                       const std::string& own_channel, const std::filesystem::path& maps_dir) {
    RowScores s;
    metrics::CompareOptions o;
    o.metrics = metrics::parse_metric_list(metric_list);
    o.metrics.insert("rmse"); // rmse_ao and its kin are the sweep's own columns
    o.channel = "AO";
    s.worst = worst_pixel(ref, img);
    // The means show a constant offset that the RMSE hides (the printed MIS's
    // 0.958 on an unoccluded plane).
    s.mean_ao = covered_mean(ref.channel("mask"), img.channel("AO"));
    s.mean_ao_reference = ref.covered_mean("AO");
    const metrics::LoadedPair loaded =
        metrics::pair_from_images(ref, img, o, "reference", "render");
    s.ao = metrics::score(loaded.pair, o);
    {
        const profile::Scope stage("score: bootstrap intervals");
        s.ao_interval =
            metrics::rmse_interval(metrics::block_errors(loaded.pair, metrics::kBootstrapBlock));
    }
    if (!maps_dir.empty()) {
        const profile::Scope stage("score: maps (PNG)");
        std::vector<std::string> notes;
        metrics::write_maps(loaded, s.ao, maps_dir, notes, false);
    }
    if (img.channels.count("AO_blurred")) {
        s.ao_blurred = rmse_only(ref, img, "AO", "AO_blurred");
    }
    // Shaded: the renderer's own shading of the reference AO is the reference
    // (an oracle's image has no shading).
    if (img.channels.count("shaded.R") && shading.channels.count("shaded_reference.R")) {
        s.shaded = rmse_only(shading, img, "shaded_reference", "shaded");
    }
    if (img.channels.count("shaded_blurred.R") && shading.channels.count("shaded_reference.R")) {
        s.shaded_blurred = rmse_only(shading, img, "shaded_reference", "shaded_blurred");
    }
    if (!own_channel.empty() && own_channel != "AO" && ref.channels.count(own_channel)) {
        s.own = rmse_only(ref, img, own_channel, "AO");
    }
    return s;
}

// Render facts (from render.json) and the key columns.
void render_fields(std::map<std::string, std::string>& v, const nlohmann::json& info) {
    v["fetches"] = std::to_string(info.at("fetches").get<int>());
    v["width"] = std::to_string(info.at("width").get<int>());
    v["height"] = std::to_string(info.at("height").get<int>());
    v["ao_radius"] = csv_number(info.at("ao_radius").get<double>());
    for (const char* pass : {"gbuffer", "layers", "ssao", "blur", "shading"}) { // layers: 0 if none
        const nlohmann::json t = info.at("passes").value(pass, nlohmann::json::object());
        v[std::string(pass) + "_ms"] = csv_number(t.value("median_ms", 0.0));
        v[std::string(pass) + "_min_ms"] = csv_number(t.value("min_ms", 0.0));
        v[std::string(pass) + "_max_ms"] = csv_number(t.value("max_ms", 0.0));
    }
    v["frame_ms"] = csv_number(info.at("frame").at("median_ms").get<double>());
    v["fps"] = csv_number(info.at("fps").get<double>());
    for (const char* key :
         {"timing_mode", "gl_renderer", "gl_version", "cpu", "isa", "code_version"}) {
        v[key] = info.at(key).get<std::string>();
    }
    v["own_channel"] = info.at("reference_channel").get<std::string>();
    v["zero_weight_samples"] = std::to_string(info.at("zero_weight_samples").get<std::uint32_t>());
}

// An oracle row's facts: no timings (it is not a render), the CPU it ran on.
void oracle_fields(std::map<std::string, std::string>& v, const nlohmann::json& info,
                   const ImageChannels& image) {
    v["fetches"] = "0";
    v["width"] = std::to_string(info.at("width").get<int>());
    v["height"] = std::to_string(info.at("height").get<int>());
    v["ao_radius"] = csv_number(info.at("ao_radius").get<double>());
    v["code_version"] = info.at("code_version").get<std::string>();
    v["cpu"] = image.attribute("cpu.model");
    v["isa"] = image.attribute("cpu.isa");
    v["timing_mode"] = "oracle (CPU, " + image.attribute("reference.seconds") + " s)";
    v["own_channel"] = "AO";
}

void score_fields(std::map<std::string, std::string>& v, const RowScores& s) {
    const metrics::ErrorStats& e = *s.ao.rmse;
    v["rmse_ao"] = csv_number(e.rmse);
    v["rmse_ao_ci_low"] = csv_number(s.ao_interval.low);
    v["rmse_ao_ci_high"] = csv_number(s.ao_interval.high);
    put_scored(v, "rmse_ao_blurred", s.ao_blurred);
    put_scored(v, "rmse_shaded", s.shaded);
    put_scored(v, "rmse_shaded_blurred", s.shaded_blurred);
    v["noise_floor"] = csv_number(e.noise_floor);
    v["rmse_ao_corrected"] = csv_number(e.corrected_rmse);
    v["mae_ao"] = csv_number(e.mae);
    v["mean_ao"] = csv_number(s.mean_ao);
    v["mean_ao_reference"] = csv_number(s.mean_ao_reference);
    v["psnr_ao"] = csv_number(e.psnr_db);
    for (const metrics::MetricUnit* m : metrics::metric_units()) {
        if (!m->sweep_values) {
            continue;
        }
        const std::vector<std::optional<double>> values = m->sweep_values(s.ao);
        for (std::size_t i = 0; i < m->sweep_columns.size(); ++i) {
            v[m->sweep_columns[i]] = values.at(i) ? csv_number(*values[i]) : "";
        }
    }
    put_scored(v, "rmse_own", s.own);
    if (s.split) {
        v["limit_samples"] = std::to_string(s.limit_samples);
        v["bias_ao"] = csv_number(std::sqrt(s.split->bias2));
        v["stddev_ao"] = csv_number(std::sqrt(s.split->variance));
        v["variance_share"] = csv_number(s.split->variance_share);
        v["bias_ao_direct"] = csv_number(std::sqrt(std::max(0.0, s.split->bias2_direct)));
    }
    v["worst_error"] = csv_number(s.worst.error);
    v["worst_x"] = std::to_string(s.worst.x);
    v["worst_y"] = std::to_string(s.worst.y);
    v["share_over_0_1"] = csv_number(s.worst.share_over_0_1);
    v["nonfinite"] = std::to_string(s.worst.nonfinite);
}

nlohmann::json read_json(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) {
        throw InputError(path.string() + ": missing (the render part did not finish this row)");
    }
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path.string() + ": not valid JSON (" + e.what() + ")");
    }
}

} // namespace ssao
