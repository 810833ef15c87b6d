// The "uff58" fuzz target: a UFF file of measured FRFs (dataset 58), parsed from memory with
// the scratch file's name (read_uff58 is this plus reading the file).
#include "fuzz/target.hpp"
#include "master/io/uff58.hpp"

namespace mowersim::fuzz {
namespace {

class Uff58Target : public Target {
 public:
  Outcome feed(std::string_view data) override {
    try {
      (void)io::parse_uff58(std::string(data), (scratch_.path() / "input.uff").string());
      return Outcome::accepted;
    } catch (const io::UffError& e) {
      return refused(e.what(), scratch_.path());
    }
  }
};

const Registration registration("uff58", [] { return std::unique_ptr<Target>(new Uff58Target); });

}  // namespace
}  // namespace mowersim::fuzz
