// A shared library of the wrong platform is refused before dlopen with a message naming the FMU,
// the binary and what is wrong (master/import/fmu.cpp, check_shared_object). The libraries are
// the built Tire.so with one field of its ELF header changed (System V ABI, "ELF header").
#include <elf.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstddef>

#include "master/import/fmu.hpp"
#include "master/import/temp_dir.hpp"
#include "tests/hardening/zip_writer.hpp"

namespace mowersim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr bool kHostIsX86() {
#if defined(__x86_64__)
  return true;
#else
  return false;
#endif
}

class WrongPlatform : public ::testing::Test {
 protected:
  WrongPlatform() : dir_("hardening-platform") {
    const fs::path stage = fs::path(MOWERSIM_FMU_DIR) / "Tire";
    description_ = test::read_bytes(stage / "modelDescription.xml");
    library_ = test::read_bytes(stage / "binaries" / "linux64" / "Tire.so");
  }
  // Imports the Tire FMU with `library` as its binary; returns the refusal ("" if imported).
  std::string import_with(const std::string& library) {
    const fs::path f = dir_.path() / "Tire.fmu";
    test::write_zip(
        f, {{"modelDescription.xml", description_}, {"binaries/linux64/Tire.so", library}});
    try {
      import::Fmu fmu(f);
      return "";
    } catch (const import::ImportError& e) {
      EXPECT_THAT(e.what(), HasSubstr(f.string() + "': cannot load binaries/linux64/Tire.so: it "));
      return e.what();
    }
  }
  std::string patched(std::size_t offset, const void* bytes, std::size_t n) const {
    std::string lib = library_;
    std::memcpy(lib.data() + offset, bytes, n);
    return lib;
  }

  import::TempDir dir_;
  std::string description_, library_;
};

TEST_F(WrongPlatform, TheBuiltLibraryPassesTheCheck) { EXPECT_EQ(import_with(library_), ""); }

TEST_F(WrongPlatform, ThirtyTwoBitLibraryIsRefused) {
  const unsigned char elf32 = ELFCLASS32;
  EXPECT_THAT(import_with(patched(EI_CLASS, &elf32, 1)), HasSubstr("is a 32-bit ELF file"));
}

TEST_F(WrongPlatform, LibraryForAnotherMachineIsRefused) {
  const std::uint16_t arm64 = EM_AARCH64, x86_64 = EM_X86_64;
  const std::uint16_t other = kHostIsX86() ? arm64 : x86_64;
  EXPECT_THAT(import_with(patched(offsetof(Elf64_Ehdr, e_machine), &other, 2)),
              HasSubstr(kHostIsX86() ? "is built for AArch64, this platform is x86-64"
                                     : "is built for x86-64, this platform is AArch64"));
}

TEST_F(WrongPlatform, BigEndianLibraryIsRefused) {
  const unsigned char msb = ELFDATA2MSB;
  EXPECT_THAT(import_with(patched(EI_DATA, &msb, 1)), HasSubstr("is a big-endian ELF file"));
}

TEST_F(WrongPlatform, ExecutableInsteadOfSharedLibraryIsRefused) {
  const std::uint16_t exec = ET_EXEC;
  EXPECT_THAT(import_with(patched(offsetof(Elf64_Ehdr, e_type), &exec, 2)),
              HasSubstr("not a shared library (ET_DYN)"));
}

TEST_F(WrongPlatform, WindowsDllOrTruncatedFileIsRefused) {
  EXPECT_THAT(import_with("MZ\x90\x00 a PE file"), HasSubstr("is not an ELF shared library"));
  EXPECT_THAT(import_with(library_.substr(0, 20)), HasSubstr("is truncated"));
}

}  // namespace
}  // namespace mowersim
