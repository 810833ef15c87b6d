// The quantity of a frequency response (what the response is per newton of force) and its
// unit: what the FRF writers and the measured-data readers share, without the solvers.
#pragma once

#include <complex>
#include <string>

namespace mowersim::analysis {

enum class FrfQuantity { receptance, mobility, accelerance };

// "receptance", "mobility", "accelerance"; throws std::invalid_argument naming the text.
FrfQuantity frf_quantity(const std::string& text);
std::string to_string(FrfQuantity q);
// Unit of the quantity per newton of input: "m/N", "m/s/N", "m/s2/N".
std::string frf_unit(FrfQuantity q);
// The factor that turns a receptance at w (rad/s) into the quantity: 1, jw or -w^2.
std::complex<double> from_receptance(FrfQuantity q, double omega);

}  // namespace mowersim::analysis
