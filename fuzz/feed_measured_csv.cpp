// The "measured_csv" fuzz target: measured FRFs as CSV (`frequency_hz,P1_re,P1_im,...` with
// "# quantity = mobility" style settings), as `mowersim diagnose --measured FILE.csv` reads them
// (diagnosis::read_measured_csv, called as it is). Its reader refuses with std::runtime_error.
#include "fuzz/target.hpp"
#include "master/diagnosis/measured.hpp"

namespace mowersim::fuzz {
namespace {

class MeasuredCsvTarget : public Target {
 public:
  Outcome feed(std::string_view data) override {
    const std::filesystem::path file = scratch_.path() / "measured.csv";
    write_file(file, data);
    try {
      (void)diagnosis::read_measured_csv(file);
      return Outcome::accepted;
    } catch (const std::runtime_error& e) {
      return refused(e.what(), scratch_.path());
    }
  }
};

const Registration registration("measured_csv",
                                [] { return std::unique_ptr<Target>(new MeasuredCsvTarget); });

}  // namespace
}  // namespace mowersim::fuzz
