// The importer refuses broken FMUs with one clear message naming the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zip.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "master/import/temp_dir.hpp"
#include "tests/fmus/fmu_test_support.hpp"

namespace mowersim::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes a zip with the given entries (name -> content).
void write_zip(const fs::path& out, const std::vector<std::pair<std::string, std::string>>& entries) {
  int err = 0;
  zip_t* z = zip_open(out.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  ASSERT_NE(z, nullptr);
  for (const auto& [name, content] : entries) {
    void* copy = std::malloc(content.size() + 1);
    std::memcpy(copy, content.data(), content.size());
    zip_source_t* src = zip_source_buffer(z, copy, content.size(), 1);
    ASSERT_GE(zip_file_add(z, name.c_str(), src, ZIP_FL_OVERWRITE), 0);
  }
  ASSERT_EQ(zip_close(z), 0);
}

class ImporterErrors : public ::testing::Test {
 protected:
  ImporterErrors() : dir_("importer-test") {
    const fs::path stage = fs::path(MOWERSIM_FMU_DIR) / "Tire";
    description_ = read(stage / "modelDescription.xml");
    binary_ = read(stage / "binaries" / "linux64" / "Tire.so");
  }
  std::string expect_error(const std::vector<std::pair<std::string, std::string>>& entries) {
    const fs::path f = dir_.path() / "broken.fmu";
    write_zip(f, entries);
    try {
      import::Fmu fmu(f);
      ADD_FAILURE() << "imported a broken FMU";
    } catch (const import::ImportError& e) {
      EXPECT_THAT(e.what(), HasSubstr(f.string()));
      return e.what();
    }
    return {};
  }
  import::TempDir dir_;
  std::string description_, binary_;
};

TEST_F(ImporterErrors, MissingFileIsNamed) {
  EXPECT_THROW(
      {
        try {
          import::Fmu fmu(dir_.path() / "nothing.fmu");
        } catch (const import::ImportError& e) {
          EXPECT_THAT(e.what(), HasSubstr("nothing.fmu' does not exist"));
          throw;
        }
      },
      import::ImportError);
}

TEST_F(ImporterErrors, NotAZipArchive) {
  const fs::path f = dir_.path() / "text.fmu";
  std::ofstream(f) << "just text";
  try {
    import::Fmu fmu(f);
    FAIL();
  } catch (const import::ImportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("text.fmu' is not a readable zip archive"));
  }
}

TEST_F(ImporterErrors, TruncatedArchive) {
  const fs::path good = fs::path(MOWERSIM_FMU_DIR) / "Tire.fmu";
  const std::string bytes = read(good);
  const fs::path f = dir_.path() / "truncated.fmu";
  std::ofstream(f, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  try {
    import::Fmu fmu(f);
    FAIL();
  } catch (const import::ImportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("truncated.fmu"));
  }
}

TEST_F(ImporterErrors, MissingModelDescription) {
  EXPECT_THAT(expect_error({{"binaries/linux64/Tire.so", binary_}}),
              HasSubstr("has no modelDescription.xml"));
}

TEST_F(ImporterErrors, MalformedXmlNamesTheLine) {
  std::string bad = description_;
  // Break line 30: an unclosed element.
  std::size_t pos = 0;
  for (int line = 1; line < 30; ++line) pos = bad.find('\n', pos) + 1;
  bad.insert(pos, "<Broken\n");
  const std::string msg = expect_error({{"modelDescription.xml", bad}, {"binaries/linux64/Tire.so", binary_}});
  EXPECT_THAT(msg, HasSubstr("modelDescription.xml:"));
  EXPECT_THAT(msg, HasSubstr("malformed XML"));
}

TEST_F(ImporterErrors, MissingAttributeNamesTheLine) {
  std::string bad = description_;
  const std::size_t at = bad.find("valueReference=\"3\"");
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(bad.begin(), bad.begin() + at, '\n'));
  bad.erase(at, std::string("valueReference=\"3\"").size());
  const std::string msg = expect_error({{"modelDescription.xml", bad}, {"binaries/linux64/Tire.so", binary_}});
  EXPECT_THAT(msg, HasSubstr("modelDescription.xml:" + std::to_string(line) + ": <ScalarVariable> has no attribute 'valueReference'"));
}

TEST_F(ImporterErrors, MissingBinary) {
  EXPECT_THAT(expect_error({{"modelDescription.xml", description_}}),
              HasSubstr("has no binary binaries/linux64/Tire.so"));
}

TEST_F(ImporterErrors, BinaryThatIsNotALibrary) {
  EXPECT_THAT(expect_error({{"modelDescription.xml", description_},
                            {"binaries/linux64/Tire.so", "not an ELF file"}}),
              HasSubstr("cannot load binaries/linux64/Tire.so"));
}

TEST_F(ImporterErrors, MissingFmi2Symbol) {
  const std::string partial = read(MOWERSIM_PARTIAL_FMU_SO);
  EXPECT_THAT(expect_error({{"modelDescription.xml", description_},
                            {"binaries/linux64/Tire.so", partial}}),
              HasSubstr("does not export fmi2"));
}

TEST_F(ImporterErrors, GuidMismatchIsNamed) {
  std::string other = description_;
  const std::string guid = import::Fmu(fs::path(MOWERSIM_FMU_DIR) / "Tire.fmu").description().guid;
  other.replace(other.find(guid), guid.size(), "{12345678-0000-0000-0000-000000000000}");
  const fs::path f = dir_.path() / "guid.fmu";
  write_zip(f, {{"modelDescription.xml", other}, {"binaries/linux64/Tire.so", binary_}});
  const import::Fmu fmu(f);
  try {
    import::FmuInstance inst(fmu, "g", fmi2CoSimulation);
    FAIL();
  } catch (const import::FmiError& e) {
    EXPECT_THAT(e.what(), HasSubstr("guid.fmu: fmi2Instantiate returned NULL"));
    EXPECT_THAT(e.what(), HasSubstr("GUID '{12345678-0000-0000-0000-000000000000}' does not match"));
  }
}

// The SSD reader's model descriptions: parsed once per version of a file, read anew when the
// file changes, and a broken one refused with the archive's name every time (not cached).
TEST_F(ImporterErrors, ArchiveModelDescriptionIsParsedOncePerVersionOfTheFile) {
  const fs::path f = dir_.path() / "description.fmu";
  write_zip(f, {{"modelDescription.xml", description_}});
  const auto first = import::archive_model_description(f);
  EXPECT_EQ(import::archive_model_description(f), first) << "the same file parsed twice";
  EXPECT_EQ(first->model_name, "Tire");
  // Another content (a different size): read anew.
  std::string renamed = description_;
  const auto at = renamed.find("modelName=\"Tire\"");
  ASSERT_NE(at, std::string::npos);
  renamed.replace(at, std::string("modelName=\"Tire\"").size(), "modelName=\"TireChanged\"");
  write_zip(f, {{"modelDescription.xml", renamed}});
  const auto second = import::archive_model_description(f);
  EXPECT_NE(second, first);
  EXPECT_EQ(second->model_name, "TireChanged");
  write_zip(f, {{"modelDescription.xml", "<fmiModelDescription"}});
  for (int i = 0; i < 2; ++i) {
    try {
      (void)import::archive_model_description(f);
      ADD_FAILURE() << "a broken model description was accepted";
    } catch (const import::ImportError& e) {
      EXPECT_THAT(e.what(), HasSubstr(f.string() + ": modelDescription.xml"));
    }
  }
}

}  // namespace
}  // namespace mowersim::testing
