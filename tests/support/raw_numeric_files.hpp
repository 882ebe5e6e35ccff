// Raw readers of HAMS/WAMIT numeric files for tests that compare against the files' own numbers
// without going through moorspec's WAMIT reader (an independent path): .1 (PER I J A B) and .3
// (PER BETA I MOD PHA RE IM), keyed by the period rounded to 1e-4 s.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

#include "moorspec/core/core.hpp"

namespace moorspec::test {

inline long period_key(double period_s) { return std::lround(period_s * 1e4); }

/// {period key, 10 i + j} -> (A, B) as written (non-dimensional).
inline std::map<std::pair<long, int>, std::pair<double, double>> read_dot1(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::map<std::pair<long, int>, std::pair<double, double>> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double per, a, b = 0.0;
    int i, j;
    if (!(s >> per >> i >> j >> a)) continue;
    s >> b;
    out[{period_key(per), 10 * i + j}] = {a, b};
  }
  return out;
}

/// {period key, beta [deg] rounded, i} -> Re + i Im as written (non-dimensional).
inline std::map<std::tuple<long, long, int>, Complex> read_dot3(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::map<std::tuple<long, long, int>, Complex> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double per, beta, mod, pha, re, im;
    int i;
    if (s >> per >> beta >> i >> mod >> pha >> re >> im) out[{period_key(per), std::lround(beta), i}] = {re, im};
  }
  return out;
}

}  // namespace moorspec::test
