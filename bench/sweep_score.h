// The sweep's second part, scoring: every row of DIR/renders.csv not yet in
// DIR/sweep.csv is scored against its reference (DIR/references/) and
// appended to sweep.csv, with its metric maps under its row folder. It reads
// only what the render part wrote, so it runs anywhere; a one-pass sweep
// scores each row from the same files right after rendering it, so both ways
// give the same CSV.
#pragma once

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "sweep_csv.h"

namespace ssao {

// sweep.csv's columns.
const std::vector<std::string>& sweep_columns();

class SweepScorer {
  public:
    // Opens (or starts) DIR/sweep.csv; `metrics` as for `compare`.
    SweepScorer(std::filesystem::path out, std::string metrics);
    ~SweepScorer();
    SweepScorer(const SweepScorer&) = delete;
    SweepScorer& operator=(const SweepScorer&) = delete;

    // Scores one renders.csv row (renders_columns()) unless already scored.
    void score(const std::vector<std::string>& renders_row);
    // Scores every row of DIR/renders.csv not yet in sweep.csv.
    void score_pending();
    int new_rows() const { return new_rows_; }
    std::size_t rows() const { return done_.size(); }

  private:
    struct Cache;
    std::filesystem::path out_;
    std::string metrics_;
    std::set<std::string> done_;
    int new_rows_ = 0;
    std::unique_ptr<Cache> cache_;
};

} // namespace ssao
