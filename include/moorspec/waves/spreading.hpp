// Directional spreading of a wave system, discretised into a few headings with weights.
//
// A solver sums response spectra over headings, S_resp(w) = sum_k w_k S(w) |H(w, beta_k)|^2, so a
// spreading function D(theta) (integral over [-pi, pi] = 1) is replaced by N headings beta_k with
// weights w_k that sum to exactly 1 (renormalised after quadrature, see MHKiT #427 for what happens
// otherwise). Headings are symmetric about the mean direction, so the weighted mean direction is
// kept exactly.
//
// Directions (moorspec convention, core.hpp): the direction waves travel TO, relative to the ship,
// stern-on 0 deg, head-on 180 deg (WAMIT beta). Headings are returned in radians, not wrapped:
// mean +- offsets (wrap them where a database lookup needs it).
#pragma once

#include <string>
#include <vector>

#include "moorspec/core/core.hpp"

namespace moorspec::waves {

enum class SpreadingType {
  none,            ///< long-crested: one heading, weight 1
  two_direction,   ///< report §6.4.4 (TERMSIM two-wave input): mean +- delta, weights 1/2 each,
                   ///< i.e. Hs_i = Hs / sqrt(2) per direction (total energy kept)
  cos2s,           ///< D = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) cos^2s((theta - mean)/2), |.| <= pi
  cosn,            ///< D = Gamma(n/2+1) / (sqrt(pi) Gamma(n/2+1/2)) cos^n(theta - mean), |.| <= pi/2
  wrapped_normal,  ///< normal distribution with std sigma wrapped onto [-pi, pi]
};

/// Spreading description (the `spreading` object of a sea-state file).
struct SpreadingSpec {
  SpreadingType type = SpreadingType::none;
  double delta_rad = 0.0;  ///< two_direction: half the angle between the two directions [rad], [0, pi/2]
  double s = 10.0;         ///< cos2s exponent [-], > 0 (swell 15..75, wind sea ~ 5..10)
  double n = 2.0;          ///< cosn exponent [-], > 0
  double sigma_rad = 0.0;  ///< wrapped_normal standard deviation [rad], in (0, pi]
  int headings = 15;       ///< continuous types: number of discrete headings, in [1, 361]
};

/// One discrete direction of a spread system.
struct HeadingWeight {
  double heading_rad = 0.0;  ///< direction waves travel to, relative to the ship [rad]
  double weight = 1.0;       ///< share of the system's energy [-], sum over headings = 1
};

/// Continuous spreading density D(theta - mean) [1/rad] for the continuous types (0 for none and
/// two_direction, which are discrete by definition).
double spreading_density_per_rad(const SpreadingSpec& spec, double offset_rad);

/// Discretises the spreading about `mean_heading_rad`. Continuous types: N equal bins covering the
/// window where the energy lies (the tails beyond it are folded into the outer bins), each weight
/// the integral of D over its bin (Gauss-Kronrod), renormalised to sum to exactly 1, heading at the
/// bin centre. Throws ModelError for invalid parameters.
std::vector<HeadingWeight> discretise_spreading(const SpreadingSpec& spec, double mean_heading_rad);

/// Short description for reports, e.g. "cos-2s s=20 (15 headings)".
std::string describe(const SpreadingSpec& spec);

}  // namespace moorspec::waves
