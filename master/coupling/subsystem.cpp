#include "master/coupling/subsystem.hpp"

#include <stdexcept>

namespace mowersim::coupling {

Eigen::SparseMatrix<double> on_pattern(const BoolMatrix& pattern, const Eigen::MatrixXd* values) {
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index c = 0; c < pattern.cols(); ++c) {
    for (Eigen::Index r = 0; r < pattern.rows(); ++r) {
      if (pattern(r, c)) t.emplace_back(static_cast<int>(r), static_cast<int>(c), values ? (*values)(r, c) : 1.0);
    }
  }
  Eigen::SparseMatrix<double> m(pattern.rows(), pattern.cols());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

int Subsystem::port_index(const std::string& port) const {
  const auto& p = ports();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].name == port) return static_cast<int>(i);
  }
  std::string known;
  for (const auto& q : p) known += (known.empty() ? "" : ", ") + q.name;
  throw std::runtime_error("subsystem '" + name() + "' has no port '" + port + "' (ports: " +
                           known + ")");
}

std::string Subsystem::event_description(int i, bool rising) const {
  // FMI 2.0 gives event indicators no names: say which one and which way it crossed.
  return "event indicator " + std::to_string(i) + (rising ? " rises through zero" : " falls through zero");
}

double Subsystem::real_variable(const std::string& variable) {
  throw std::runtime_error("subsystem '" + name() + "' has no readable variable '" + variable +
                           "' (it exposes only its states and ports)");
}

double Subsystem::cs_real_variable(const std::string& variable) { return real_variable(variable); }

}  // namespace mowersim::coupling
