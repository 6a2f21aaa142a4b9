#include "bench/progress.h"

#include <cstdio>

#include <unistd.h>

namespace ssao {

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
    finish();
}

void ProgressBar::update(double fraction) {
    if (!enabled_) {
        return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const int permille = static_cast<int>(fraction * 1000);
    if (finished_ || permille <= last_permille_) {
        return;
    }
    last_permille_ = permille;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r%s [%s] %5.1f%%  %.0f s left ", label_.c_str(), bar.c_str(),
                 100 * fraction, left);
    std::fflush(stderr);
}

void ProgressBar::finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (enabled_ && !finished_ && last_permille_ >= 0) {
        std::fprintf(stderr, "\n");
    }
    finished_ = true;
}

} // namespace ssao
