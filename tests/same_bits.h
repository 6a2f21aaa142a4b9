// Whether two arrays hold the same bits (NaNs and signed zeros included):
// the check of the bit-identity claims, shared by every test executable.
#pragma once

#include <cstring>
#include <vector>

namespace ssao::test {

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

} // namespace ssao::test
