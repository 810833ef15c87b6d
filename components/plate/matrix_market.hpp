// Small Matrix Market reader and writer for real sparse matrices (NIST Matrix Market exchange
// format, "coordinate" and "array", "real"/"integer"/"double", "general"/"symmetric").
// Part of mowersim_plate_resource: depends on Eigen only.
#pragma once

#include <Eigen/SparseCore>
#include <stdexcept>
#include <string>

namespace mowersim::plate {

// Every error while reading or validating a resource; the message starts with the file name
// and, where it applies, ":<line>".
class ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a real matrix. Symmetric files must hold the lower triangle only (as the format
// prescribes); they are expanded to full storage. Duplicate coordinate entries, indices out of
// range, non-finite values, missing or extra entries and trailing text are refused with
// ResourceError("<path>:<line>: ...").
Eigen::SparseMatrix<double> read_matrix_market(const std::string& path);

// Writes `a` as "coordinate real symmetric" (lower triangle; `a` must be symmetric, only the
// lower triangle is read) or "coordinate real general", values with 17 significant digits so
// that a round trip is exact. Throws ResourceError if the file cannot be written.
void write_matrix_market(const std::string& path, const Eigen::SparseMatrix<double>& a,
                         bool symmetric, const std::string& comment = "");

}  // namespace mowersim::plate
