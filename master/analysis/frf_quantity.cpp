#include "master/analysis/frf_quantity.hpp"

#include <stdexcept>

namespace mowersim::analysis {

FrfQuantity frf_quantity(const std::string& text) {
  if (text == "receptance") return FrfQuantity::receptance;
  if (text == "mobility") return FrfQuantity::mobility;
  if (text == "accelerance") return FrfQuantity::accelerance;
  throw std::invalid_argument("FRF quantity must be receptance, mobility or accelerance, got '" +
                              text + "'");
}

std::string to_string(FrfQuantity q) {
  switch (q) {
    case FrfQuantity::receptance:
      return "receptance";
    case FrfQuantity::mobility:
      return "mobility";
    case FrfQuantity::accelerance:
      return "accelerance";
  }
  return "";
}

std::string frf_unit(FrfQuantity q) {
  switch (q) {
    case FrfQuantity::receptance:
      return "m/N";
    case FrfQuantity::mobility:
      return "m/s/N";
    case FrfQuantity::accelerance:
      return "m/s2/N";
  }
  return "";
}

std::complex<double> from_receptance(FrfQuantity q, double omega) {
  switch (q) {
    case FrfQuantity::mobility:
      return {0.0, omega};
    case FrfQuantity::accelerance:
      return {-omega * omega, 0.0};
    default:
      return {1.0, 0.0};
  }
}

}  // namespace mowersim::analysis
