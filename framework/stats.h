// stats.h: summaries the benchmarks print.
#pragma once
#include <algorithm>
#include <vector>

namespace texmap {

inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

}  // namespace texmap
