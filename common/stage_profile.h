// Wall-clock time per named stage of a run (`sweep --profile`,
// `reproduce --profile`): a Scope adds its lifetime to its stage's total.
// Stages nest (a stage's time includes its inner stages'); the table lists
// them in order of first use. Off by default, when a Scope costs one load
// of an atomic flag. Thread-safe.
#pragma once

#include <chrono>
#include <iosfwd>

namespace ssao::profile {

void enable(bool on);
bool enabled();

// Adds `seconds` (and one call) to `stage`; `stage` must outlive the run
// (a string literal).
void add(const char* stage, double seconds);

// The table of every stage so far: calls, total seconds, share of `wall_s`.
void print(std::ostream& out, double wall_s);

// Successive stages of one block: each next() ends the stage before.
class Sequence {
  public:
    explicit Sequence(const char* first) { next(first); }
    ~Sequence() { stop(); }
    void next(const char* stage) {
        stop();
        if (enabled()) {
            stage_ = stage;
            start_ = std::chrono::steady_clock::now();
        }
    }
    void stop() {
        if (stage_) {
            add(stage_,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
            stage_ = nullptr;
        }
    }
    Sequence(const Sequence&) = delete;
    Sequence& operator=(const Sequence&) = delete;

  private:
    const char* stage_ = nullptr;
    std::chrono::steady_clock::time_point start_{};
};

// Adds its lifetime to `stage`.
class Scope {
  public:
    explicit Scope(const char* stage) : sequence_(stage) {}

  private:
    Sequence sequence_;
};

} // namespace ssao::profile
