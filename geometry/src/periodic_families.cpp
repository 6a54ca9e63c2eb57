// The named periodic surface models of Wang (2009), Fig. 1, in eq. 3.1's
// terms (implicit_solid.h lists the formulas). Products of cosines and sines
// are written as sums by the product-to-sum identities; a sine is a cosine
// with phase d = -1/4 of a period.
#include <cmath>

#include "cspace/geometry/implicit_solid.h"

namespace cspace::geometry {

namespace {

constexpr double kSine = -0.25;  // sin(2 pi u) = cos(2 pi (u - 1/4))

// mu cos(2 pi (a x + b y + c z) / period + 2 pi d): kappa = scale / period, and the
// phase d (in periods) is multiplied back by the period.
PeriodicTerm Term(double mu, double scale, double period, double a, double b, double c, double d) {
  return {mu, scale / period, a, b, c, d * period / scale};
}

}  // namespace

std::optional<PeriodicFamily> PeriodicFamilyByName(const std::string& name) {
  if (name == "P") return PeriodicFamily::kP;
  if (name == "D") return PeriodicFamily::kD;
  if (name == "G") return PeriodicFamily::kG;
  if (name == "I-WP") return PeriodicFamily::kIwp;
  if (name == "micelle") return PeriodicFamily::kMicelle;
  if (name == "lamellae") return PeriodicFamily::kLamellae;
  if (name == "rods") return PeriodicFamily::kRods;
  return std::nullopt;
}

std::vector<PeriodicTerm> PeriodicFamilyTerms(PeriodicFamily family, double period, double level,
                                              double scale) {
  const double T = period;
  switch (family) {
    case PeriodicFamily::kP:
      return {Term(1, 1, T, 1, 0, 0, 0), Term(1, 1, T, 0, 1, 0, 0), Term(1, 1, T, 0, 0, 1, 0)};
    case PeriodicFamily::kD:
      // cos X cos Y cos Z = 1/4 [cos(X+Y+Z) + cos(X+Y-Z) + cos(X-Y+Z) + cos(-X+Y+Z)];
      // sin X sin Y sin Z = 1/4 [sin(X+Y-Z) + sin(X-Y+Z) + sin(-X+Y+Z) - sin(X+Y+Z)].
      return {Term(0.25, 1, T, 1, 1, 1, 0),       Term(0.25, 1, T, 1, 1, -1, 0),
              Term(0.25, 1, T, 1, -1, 1, 0),      Term(0.25, 1, T, -1, 1, 1, 0),
              Term(0.25, 1, T, 1, 1, 1, kSine),   Term(-0.25, 1, T, 1, 1, -1, kSine),
              Term(-0.25, 1, T, 1, -1, 1, kSine), Term(-0.25, 1, T, -1, 1, 1, kSine)};
    case PeriodicFamily::kG:
      // sin X cos Y = 1/2 [sin(X+Y) + sin(X-Y)], and cyclically.
      return {Term(0.5, 1, T, 1, 1, 0, kSine), Term(0.5, 1, T, 1, -1, 0, kSine),
              Term(0.5, 1, T, 0, 1, 1, kSine), Term(0.5, 1, T, 0, 1, -1, kSine),
              Term(0.5, 1, T, 1, 0, 1, kSine), Term(0.5, 1, T, -1, 0, 1, kSine)};
    case PeriodicFamily::kIwp:
      // 2 cos X cos Y = cos(X+Y) + cos(X-Y), and cyclically; then - cos 2X - ...
      return {Term(1, 1, T, 1, 1, 0, 0),  Term(1, 1, T, 1, -1, 0, 0), Term(1, 1, T, 0, 1, 1, 0),
              Term(1, 1, T, 0, 1, -1, 0), Term(1, 1, T, 1, 0, 1, 0),  Term(1, 1, T, 1, 0, -1, 0),
              Term(-1, 2, T, 1, 0, 0, 0), Term(-1, 2, T, 0, 1, 0, 0), Term(-1, 2, T, 0, 0, 1, 0)};
    case PeriodicFamily::kMicelle:
      return {PeriodicTerm{level, 0, 0, 0, 0, 0}, Term(-scale, 1, T, 1, 0, 0, 0),
              Term(-scale, 1, T, 0, 1, 0, 0), Term(-scale, 1, T, 0, 0, 1, 0)};
    case PeriodicFamily::kLamellae:
      return {Term(1, 1, T, 0, 0, 1, 0)};
    case PeriodicFamily::kRods: {
      const double h = std::sqrt(3.0) / 2;
      return {PeriodicTerm{level, 0, 0, 0, 0, 0}, Term(-scale, 1, T, 1, 0, 0, 0),
              Term(-scale, 1, T, -0.5, h, 0, 0), Term(-scale, 1, T, -0.5, -h, 0, 0)};
    }
  }
  return {};
}

}  // namespace cspace::geometry
