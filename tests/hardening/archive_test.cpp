// FMU unpacking that an archive cannot escape (master/import/archive.cpp, docs/hardening.md):
// each hostile archive is made here with libzip, refused with a message naming the FMU and the
// entry, and leaves no byte outside the extraction folder.
#include "master/import/archive.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <set>

#include "master/import/temp_dir.hpp"
#include "tests/hardening/zip_writer.hpp"

namespace mowersim {
namespace {

namespace fs = std::filesystem;
using test::ZipEntry;
using ::testing::HasSubstr;

const std::string kDescription = "<fmiModelDescription fmiVersion=\"2.0\"/>\n";

class Archive : public ::testing::Test {
 protected:
  Archive()
      : root_("hardening-archive"),
        fmu_(root_.path() / "hostile.fmu"),
        dest_(root_.path() / "dest") {}

  // Extracts the archive made of `entries` and returns the refusal's message ("" if accepted).
  std::string extract(const std::vector<ZipEntry>& entries,
                      const import::ExtractLimits& limits = {}) {
    test::write_zip(fmu_, entries);
    return extract_written(limits);
  }
  std::string extract_written(const import::ExtractLimits& limits = {}) {
    try {
      import::extract_archive(fmu_, dest_, limits);
    } catch (const import::ImportError& e) {
      EXPECT_THAT(e.what(), HasSubstr(fmu_.string()));  // names the FMU file
      return e.what();
    }
    return "";
  }
  // Every path below the test's folder that is neither the archive nor in the extraction folder:
  // where an escaping entry would have landed.
  std::set<fs::path> written_outside() const {
    std::set<fs::path> out;
    for (auto it = fs::recursive_directory_iterator(root_.path());
         it != fs::recursive_directory_iterator(); ++it) {
      if (it->path() == dest_) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->path() != fmu_) out.insert(it->path());
    }
    return out;
  }
  // Everything the extraction wrote.
  std::set<fs::path> extracted() const {
    std::set<fs::path> out;
    if (!fs::exists(dest_)) return out;
    for (const auto& e : fs::recursive_directory_iterator(dest_))
      out.insert(fs::relative(e.path(), dest_));
    return out;
  }

  import::TempDir root_;
  fs::path fmu_, dest_;
};

TEST_F(Archive, WellFormedFmuIsExtractedWithItsFoldersAndBytes) {
  const std::string binary(70'000, '\x7f');  // more than one read buffer (64 KiB)
  EXPECT_EQ(extract({{"modelDescription.xml", kDescription},
                     {"binaries/linux64/", ""},
                     {"binaries/linux64/m.so", binary},
                     {"resources/data/table.txt", "1 2 3\n"}}),
            "");
  EXPECT_EQ(test::read_bytes(dest_ / "modelDescription.xml"), kDescription);
  EXPECT_EQ(test::read_bytes(dest_ / "binaries/linux64/m.so"), binary);
  EXPECT_EQ(test::read_bytes(dest_ / "resources/data/table.txt"), "1 2 3\n");
  EXPECT_TRUE(written_outside().empty());
}

TEST_F(Archive, DotDotEntryIsRefusedAndWritesNothingOutside) {
  // One level up is the test's folder, two levels up the system's temporary folder.
  const std::string canary = "mowersim-canary-" + std::to_string(::getpid());
  for (const std::string& name : {std::string("resources/../../evil.txt"), "../../" + canary,
                                  std::string("resources/a/../../../evil.txt")}) {
    SCOPED_TRACE(name);
    fs::remove_all(dest_);
    const std::string why = extract({{"modelDescription.xml", kDescription}, {name, "escaped"}});
    EXPECT_THAT(why, HasSubstr("entry '" + name + "' has a '..' component"));
    EXPECT_TRUE(written_outside().empty());
    EXPECT_FALSE(fs::exists(fs::temp_directory_path() / canary));
    EXPECT_TRUE(extracted().empty()) << "refused before any byte is written";
  }
}

TEST_F(Archive, AbsolutePathIsRefusedAndWritesNothingOutside) {
  const fs::path target = root_.path() / "evil.txt";
  const std::string why =
      extract({{"modelDescription.xml", kDescription}, {target.string(), "escaped"}});
  EXPECT_THAT(why, HasSubstr("has an absolute path"));
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(written_outside().empty());
  EXPECT_TRUE(extracted().empty());
}

TEST_F(Archive, SymbolicLinkEntryIsRefused) {
  // A link to the test's folder, then a file "through" it: the classic two-step escape.
  const std::string why = extract({{"modelDescription.xml", kDescription},
                                   {"resources/link", root_.path().string(), S_IFLNK | 0777},
                                   {"resources/link/evil.txt", "escaped"}});
  EXPECT_THAT(why, HasSubstr("entry 'resources/link' is a symbolic link"));
  EXPECT_TRUE(written_outside().empty());
  EXPECT_TRUE(extracted().empty());
}

TEST_F(Archive, SpecialFileEntryIsRefused) {
  const std::string why =
      extract({{"modelDescription.xml", kDescription}, {"resources/pipe", "", S_IFIFO | 0644}});
  EXPECT_THAT(why, HasSubstr("entry 'resources/pipe' is a special file"));
  EXPECT_TRUE(extracted().empty());
}

TEST_F(Archive, SecondModelDescriptionIsRefused) {
  // libzip will not write two entries of one name: write two names and make them equal.
  test::write_zip(fmu_,
                  {{"modelDescription.xml", kDescription}, {"modelDescriptioX.xml", "<other/>"}});
  test::patch_bytes(fmu_, "modelDescriptioX.xml", "modelDescription.xml");
  const std::string why = extract_written();
  EXPECT_THAT(why, HasSubstr("entry 'modelDescription.xml' appears twice"));
  EXPECT_TRUE(extracted().empty());
}

TEST_F(Archive, DuplicateNamesAreRefusedAlsoWhenSpelledDifferently) {
  // "resources/./a.txt" and "resources/a.txt" are one file once normalized.
  const std::string why = extract({{"modelDescription.xml", kDescription},
                                   {"resources/a.txt", "first"},
                                   {"resources/./a.txt", "second"}});
  EXPECT_THAT(why, HasSubstr("entry 'resources/./a.txt' appears twice"));
}

TEST_F(Archive, FileWhereAnotherEntryNeedsAFolderIsRefused) {
  const std::string why = extract({{"modelDescription.xml", kDescription},
                                   {"resources", "a file"},
                                   {"resources/a.txt", "below a file"}});
  EXPECT_THAT(why,
              HasSubstr("entry 'resources/a.txt' needs 'resources' as a folder, but it is a file"));
}

TEST_F(Archive, MissingModelDescriptionIsRefused) {
  // One in a subfolder does not count: FMI 2.0 (section 2.3) puts it at the root.
  const std::string why = extract({{"resources/modelDescription.xml", kDescription}});
  EXPECT_THAT(why, HasSubstr("has no modelDescription.xml at its root"));
  EXPECT_TRUE(extracted().empty());
}

TEST_F(Archive, BackslashOrEmptyNamesAreRefused) {
  EXPECT_THAT(extract({{"modelDescription.xml", kDescription}, {"binaries\\linux64\\m.so", "x"}}),
              HasSubstr("has a backslash in its name"));
  EXPECT_THAT(extract({{"modelDescription.xml", kDescription}, {"./", ""}}),
              HasSubstr("names no file or folder"));
}

TEST_F(Archive, EntryLargerThanTheBoundIsRefused) {
  import::ExtractLimits limits;
  limits.max_entry_bytes = 1 << 20;  // 1 MiB
  const std::string why = extract({{"modelDescription.xml", kDescription},
                                   {"resources/big.bin", std::string((1 << 20) + 1, 'x')}},
                                  limits);
  EXPECT_THAT(why, HasSubstr("entry 'resources/big.bin' expands to 1048577 bytes, more than the "
                             "limit of 1048576 bytes per entry"));
  EXPECT_TRUE(extracted().empty());
}

TEST_F(Archive, TotalLargerThanTheBoundIsRefused) {
  import::ExtractLimits limits;
  limits.max_total_bytes = 1 << 20;  // 1 MiB in all; three entries of 400 kB each
  const std::string part(400'000, 'y');
  const std::string why = extract({{"modelDescription.xml", kDescription},
                                   {"resources/1", part},
                                   {"resources/2", part},
                                   {"resources/3", part}},
                                  limits);
  EXPECT_THAT(
      why, HasSubstr("expands to more than the limit of 1048576 bytes (at entry 'resources/3')"));
  EXPECT_TRUE(extracted().empty());
}

TEST_F(Archive, ZipBombIsRefusedByTheDefaultRatio) {
  // 100 MiB of zeros deflate to about 100 kB: a ratio near 1000, five times the default limit
  // (200), above the floor (64 MiB) from which the ratio is checked, below the size limits.
  const std::string why = extract({{"modelDescription.xml", kDescription},
                                   {"resources/zeros.bin", std::string(100u << 20, '\0')}});
  EXPECT_THAT(why, HasSubstr("refused as a zip bomb"));
  EXPECT_THAT(why, HasSubstr("more than the limit of 200 times"));
  EXPECT_TRUE(extracted().empty());
}

TEST_F(Archive, TooManyEntriesAreRefused) {
  import::ExtractLimits limits;
  limits.max_entries = 3;
  const std::string why =
      extract({{"modelDescription.xml", kDescription}, {"a", ""}, {"b", ""}, {"c", ""}}, limits);
  EXPECT_THAT(why, HasSubstr("has 4 entries, more than the limit of 3"));
}

TEST_F(Archive, FmuThatIsADirectoryIsRefused) {
  fs::create_directory(fmu_);
  EXPECT_THAT(extract_written(), HasSubstr("is not a regular file"));
}

}  // namespace
}  // namespace mowersim
