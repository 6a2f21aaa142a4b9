#include "bench/folder/guard.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sys/file.h>
#include <unistd.h>

#include "bench/folder/layout.h"
#include "common/error.h"

namespace ssao {

FolderLock::FolderLock(const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    const std::filesystem::path path = dir / "sweep.lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
        throw InputError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        std::ifstream in(path);
        std::string holder;
        std::getline(in, holder);
        ::close(fd_);
        fd_ = -1;
        throw InputError(dir.string() + " is in use by another sweep (" +
                         (holder.empty() ? "holder unknown" : holder) +
                         "); wait for it to finish, or sweep into another folder");
    }
    const std::time_t now = std::time(nullptr);
    char when[32];
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
    const std::string holder = "pid " + std::to_string(::getpid()) + ", since " + when + "\n";
    if (::ftruncate(fd_, 0) != 0 ||
        ::write(fd_, holder.data(), holder.size()) != static_cast<ssize_t>(holder.size())) {
        std::cerr << "ssaobench: note: " << path.string() << ": cannot record the holder\n";
    }
}

FolderLock::~FolderLock() {
    if (fd_ >= 0) {
        ::close(fd_); // releases the lock; the file stays, naming the last holder
    }
}

std::size_t drop_rows_without_files(const std::filesystem::path& dir,
                                    const std::filesystem::path& csv,
                                    const std::vector<std::string>& columns) {
    if (!std::filesystem::exists(csv)) {
        return 0;
    }
    CsvTable t = open_csv(csv, columns);
    std::vector<std::vector<std::string>> kept;
    std::string first;
    for (auto& row : t.rows) {
        const std::string row_dir = t.at(row, "row_dir");
        bool present = true;
        try {
            for (const std::filesystem::path& file : row_files(dir, row_dir)) {
                present = present && std::filesystem::exists(file);
            }
        } catch (const InputError&) {
            present = false; // render.json gone or unreadable
        }
        // The files it is scored against (renders.csv names its limit too).
        for (const char* other : {"reference", "limit"}) {
            const int c = t.column(other);
            const std::string& file = c < 0 ? std::string() : row[static_cast<std::size_t>(c)];
            present = present && (file.empty() || std::filesystem::exists(dir / file));
        }
        if (present) {
            kept.push_back(std::move(row));
        } else if (first.empty()) {
            first = row_dir;
        }
    }
    const std::size_t dropped = t.rows.size() - kept.size();
    if (dropped > 0) {
        t.rows = std::move(kept);
        write_csv(csv, t);
        std::cout << csv.filename().string() << ": " << dropped
                  << " finished rows had lost their files (first: " << first
                  << "); they are done again\n";
    }
    return dropped;
}

namespace {

std::string header_line(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::string header;
    std::getline(in, header);
    return header;
}

bool is_table(const std::filesystem::path& path) {
    return std::filesystem::exists(path) && std::filesystem::file_size(path) > 0;
}

std::filesystem::path free_stale_name(const std::filesystem::path& path) {
    std::filesystem::path name = path.string() + ".stale";
    for (int k = 2; std::filesystem::exists(name); ++k) {
        name = path.string() + ".stale-" + std::to_string(k);
    }
    return name;
}

} // namespace

bool set_aside_tables_without_hashes(const std::filesystem::path& dir) {
    const std::filesystem::path renders = dir / "renders.csv";
    const std::filesystem::path sweep = dir / "sweep.csv";
    std::string expected;
    for (const std::string& c : renders_columns()) {
        expected += (expected.empty() ? "" : ",") + c;
    }
    // sweep.csv's whole header is the full build's (its metrics); its hash
    // column, and the layers' pass time after it came, tell an old table in
    // either build (every row of such a table is stale by its code hash too).
    const std::string sweep_header = is_table(sweep) ? header_line(sweep) : "";
    const bool old_renders = is_table(renders) && header_line(renders) != expected;
    const bool old_sweep =
        is_table(sweep) && (sweep_header.find(",score_hash,") == std::string::npos ||
                            sweep_header.find(",layers_ms,") == std::string::npos);
    if (!old_renders && !old_sweep) {
        return false;
    }
    std::cout << "sweep: " << dir.string()
              << "'s tables were made before rows carried the hash of their code (or by another "
                 "version): every row is done again; the old tables are kept as *.csv.stale\n";
    for (const auto& path : {renders, sweep}) {
        if (std::filesystem::exists(path)) {
            std::filesystem::rename(path, free_stale_name(path));
        }
    }
    return true;
}

std::size_t remove_stale_temporaries(const std::filesystem::path& dir) {
    static const std::regex temporary(R"(.*\.tmp-[0-9]+-[0-9]+$)");
    std::vector<std::filesystem::path> stale;
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        if (it->is_regular_file(ec) &&
            std::regex_match(it->path().filename().string(), temporary)) {
            stale.push_back(it->path());
        }
    }
    for (const auto& path : stale) {
        std::filesystem::remove(path, ec);
    }
    if (!stale.empty()) {
        std::cout << "sweep: removed " << stale.size()
                  << " temporary files an interrupted run left (first: " << stale.front().string()
                  << ")\n";
    }
    return stale.size();
}

void reject_duplicate_keys(const CsvTable& t, const std::filesystem::path& path) {
    std::map<std::string, std::size_t> seen;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const auto [it, fresh] = seen.emplace(sweep_row_key(t, t.rows[r]), r);
        if (!fresh) {
            throw InputError(path.string() + ": the row " + it->first + " appears twice (lines " +
                             std::to_string(it->second + 2) + " and " + std::to_string(r + 2) +
                             "); a folder swept by two processes at once? Rebuild it with a "
                             "new sweep");
        }
    }
}

} // namespace ssao
