// What a metric derives from the reference image alone, kept for the next
// pairs scored against the same reference. A sweep scores every row of a
// view against one reference, so FLIP and VDP-style would otherwise redo
// half of their work (the reference's filters, pyramid and CSF) every row.
//
// An entry is found by its exact inputs, compared byte for byte with the
// parameters among them, so a hit returns what recomputing would return:
// no result can depend on what was scored before it. The value is computed
// outside the lock, so a metric's own parallel loops cannot deadlock on it
// (two threads may compute one entry at once; both give the same bits, and
// the first stored is kept). Entries are dropped, least recently used
// first, to stay under a memory budget.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <list>
#include <memory>
#include <mutex>
#include <type_traits>
#include <utility>
#include <vector>

namespace ssao::metrics {

// The inputs of one entry, as bytes.
class MemoKey {
  public:
    MemoKey& add(const std::vector<float>& values) {
        add(static_cast<std::uint64_t>(values.size()));
        append(values.data(), values.size() * sizeof(float));
        return *this;
    }
    template <class T> MemoKey& add(T value) {
        static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
        append(&value, sizeof value);
        return *this;
    }
    std::size_t bytes() const { return bytes_.size(); }
    bool operator==(const MemoKey& other) const { return bytes_ == other.bytes_; }

  private:
    void append(const void* data, std::size_t n) {
        if (n == 0) {
            return;
        }
        const std::size_t at = bytes_.size();
        bytes_.resize(at + n);
        std::memcpy(bytes_.data() + at, data, n);
    }
    std::vector<unsigned char> bytes_;
};

struct MemoCounts {
    std::size_t hits = 0;
    std::size_t misses = 0;
};

// What tests and benchmarks see of a metric's memo: its counts, and emptying it.
class MemoControl {
  public:
    virtual ~MemoControl() = default;
    virtual MemoCounts counts() const = 0;
    virtual void clear() = 0;
};

// T has `std::size_t bytes() const`, its memory.
template <class T> class ReferenceMemo final : public MemoControl {
  public:
    explicit ReferenceMemo(std::size_t budget_bytes) : budget_(budget_bytes) {}

    // The entry for `key`, made by `make()` (returning T) when absent.
    template <class Make> std::shared_ptr<const T> get(MemoKey key, Make&& make) {
        if (std::shared_ptr<const T> found = find(key)) {
            return found;
        }
        auto made = std::make_shared<const T>(make());
        return store(std::move(key), std::move(made));
    }

    MemoCounts counts() const override {
        const std::lock_guard<std::mutex> lock(mutex_);
        return counts_;
    }
    void clear() override {
        const std::lock_guard<std::mutex> lock(mutex_);
        entries_.clear();
        used_ = 0;
    }

  private:
    struct Entry {
        MemoKey key;
        std::shared_ptr<const T> value;
        std::size_t bytes;
    };

    std::shared_ptr<const T> find(const MemoKey& key) {
        const std::lock_guard<std::mutex> lock(mutex_);
        for (auto it = entries_.begin(); it != entries_.end(); ++it) {
            if (it->key == key) {
                entries_.splice(entries_.begin(), entries_, it); // most recent first
                ++counts_.hits;
                return it->value;
            }
        }
        ++counts_.misses;
        return nullptr;
    }

    std::shared_ptr<const T> store(MemoKey key, std::shared_ptr<const T> value) {
        const std::lock_guard<std::mutex> lock(mutex_);
        for (const Entry& e : entries_) {
            if (e.key == key) {
                return e.value; // another thread stored it meanwhile
            }
        }
        const std::size_t bytes = key.bytes() + value->bytes();
        if (bytes > budget_) {
            return value; // too large to keep
        }
        while (used_ + bytes > budget_) {
            used_ -= entries_.back().bytes;
            entries_.pop_back();
        }
        entries_.push_front({std::move(key), value, bytes});
        used_ += bytes;
        return value;
    }

    const std::size_t budget_;
    mutable std::mutex mutex_;
    std::list<Entry> entries_;
    std::size_t used_ = 0;
    MemoCounts counts_;
};

} // namespace ssao::metrics
