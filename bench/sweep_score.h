// The sweep's second part, scoring: every row of DIR/renders.csv not yet in
// DIR/sweep.csv is scored against its reference (DIR/references/) and
// appended to sweep.csv, with its metric maps under its row folder. It reads
// only what the render part wrote, so it runs anywhere; a one-pass sweep
// scores each row right after rendering it, from the image it has just
// written (still in memory: the files hold the same floats), so both ways
// give the same CSV.
#pragma once

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "bench/sweep_csv.h"
#include "common/image.h"

namespace ssao {

// sweep.csv's columns.
const std::vector<std::string>& sweep_columns();

class SweepScorer {
  public:
    // Opens (or starts) DIR/sweep.csv; `metrics` as for `compare`; with
    // `maps`, each row's metric maps go under its folder (maps/).
    SweepScorer(std::filesystem::path out, std::string metrics, bool maps = true);
    ~SweepScorer();
    SweepScorer(const SweepScorer&) = delete;
    SweepScorer& operator=(const SweepScorer&) = delete;

    // Scores one renders.csv row (renders_columns()) unless already scored:
    // `image` when given (what the row's render.exr holds, still in memory),
    // else the row's image file.
    void score(const std::vector<std::string>& renders_row, const ImageChannels* image = nullptr);
    // Scores every row of DIR/renders.csv not yet in sweep.csv.
    void score_pending();
    int new_rows() const { return new_rows_; }
    std::size_t rows() const { return done_.size(); }

  private:
    struct Cache;
    std::filesystem::path out_;
    std::string metrics_;
    bool maps_;
    std::set<std::string> done_;
    int new_rows_ = 0;
    std::unique_ptr<Cache> cache_;
};

} // namespace ssao
