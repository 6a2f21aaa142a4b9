// A progress bar on stderr with an estimate of the time left; silent when
// stderr is not a terminal. update() may be called from any thread.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace ssao {

class ProgressBar {
  public:
    explicit ProgressBar(std::string label);
    ~ProgressBar();
    void update(double fraction);
    void finish();

  private:
    std::string label_;
    bool enabled_;
    int last_permille_ = -1;
    bool finished_ = false;
    std::chrono::steady_clock::time_point start_;
    std::mutex mutex_;
};

} // namespace ssao
