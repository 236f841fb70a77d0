#include <gtest/gtest.h>

#include <filesystem>

#include "../test_support.hpp"
#include "master/model_description.hpp"
#include "master/zip_extract.hpp"

using namespace rotorsim::master;
namespace fs = std::filesystem;

TEST(ZipExtract, EntryNameRules) {
    EXPECT_EQ(unsafe_entry_reason("binaries/linux64/a.so"), "");
    EXPECT_EQ(unsafe_entry_reason("./resources/x..y"), "");
    EXPECT_NE(unsafe_entry_reason("/etc/passwd"), "");
    EXPECT_NE(unsafe_entry_reason("a/../../b"), "");
    EXPECT_NE(unsafe_entry_reason(".."), "");
    EXPECT_NE(unsafe_entry_reason("a\\b"), "");
    EXPECT_NE(unsafe_entry_reason("C:/x"), "");
}

TEST(ZipExtract, ExtractsNestedFilesAndEnforcesTheSizeCap) {
    master_test::Sandbox sb;
    master_test::write_zip(sb.files + "/a.zip", {{"d/e/f.txt", "hello"}, {"g.txt", std::string(1000, 'x')}});
    auto names = extract_zip(sb.files + "/a.zip", sb.tmp, "a.zip");
    EXPECT_EQ(names.size(), 2u);
    EXPECT_EQ(master_test::read_text(sb.tmp + "/d/e/f.txt"), "hello");
    fs::remove_all(sb.tmp);
    fs::create_directories(sb.tmp);
    ZipLimits small;
    small.max_total_bytes = 500;
    try {
        extract_zip(sb.files + "/a.zip", sb.tmp, "a.zip", small);
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "a.zip: archive expands to 1005 bytes, more than the run's extraction limit of 500 bytes");
    }
    EXPECT_TRUE(master_test::Sandbox::listing(sb.tmp).empty()) << "refused from the declared sizes: nothing written";
    ZipLimits few;
    few.max_entries = 1;
    EXPECT_THROW(extract_zip(sb.files + "/a.zip", sb.cwd, "a.zip", few), InputError);
}

TEST(ZipExtract, DuplicateEntriesAreRefused) {
    master_test::Sandbox sb;
    // "./x" and "x" are different zip entries but the same file.
    master_test::write_zip(sb.files + "/a.zip", {{"x", "1"}, {"./x", "2"}});
    try {
        extract_zip(sb.files + "/a.zip", sb.tmp, "a.zip");
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "a.zip: ./x: duplicate zip entry");
    }
}

// Python's zipfile.writestr and several FMU exporters write Unix permission bits without file-type
// bits; unzip, FMPy and fmusim take those as regular files (folders when the name ends in '/').
TEST(ZipExtract, PermissionBitsWithoutAFileTypeAreAFileOrAFolder) {
    master_test::Sandbox sb;
    master_test::write_zip(sb.files + "/a.zip", {{"dir/", "", false, 0700u},
                                                 {"dir/f.txt", "hello", false, 0600u},
                                                 {"g.txt", "x", false, 0u}});
    auto names = extract_zip(sb.files + "/a.zip", sb.tmp, "a.zip");
    EXPECT_EQ(names.size(), 3u);
    EXPECT_EQ(master_test::read_text(sb.tmp + "/dir/f.txt"), "hello");
    EXPECT_EQ(master_test::read_text(sb.tmp + "/g.txt"), "x");
    EXPECT_TRUE(fs::is_directory(sb.tmp + "/dir"));
}

TEST(ZipExtract, DeclaredSpecialFilesAreRefused) {
    EXPECT_EQ(unsafe_mode_reason(0100644), "");
    EXPECT_EQ(unsafe_mode_reason(040755), "");
    EXPECT_EQ(unsafe_mode_reason(0600), "");
    EXPECT_EQ(unsafe_mode_reason(0120777), "symbolic link");
    EXPECT_EQ(unsafe_mode_reason(010644), "named pipe");
    EXPECT_EQ(unsafe_mode_reason(020644), "character device");
    EXPECT_EQ(unsafe_mode_reason(060644), "block device");
    EXPECT_EQ(unsafe_mode_reason(0140644), "socket");
    master_test::Sandbox sb;
    master_test::write_zip(sb.files + "/a.zip", {{"ok.txt", "1"}, {"fifo", "", false, 010644u}});
    try {
        extract_zip(sb.files + "/a.zip", sb.tmp, "a.zip");
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "a.zip: fifo: unsafe zip entry: named pipe");
    }
    EXPECT_TRUE(master_test::Sandbox::listing(sb.tmp).empty());
}

// One budget for the whole run: the fourth extraction of the same archive is refused from the
// declared sizes, before it writes anything.
TEST(ZipExtract, TheBudgetIsSharedByEveryExtractionOfARun) {
    master_test::Sandbox sb;
    master_test::write_zip(sb.files + "/a.zip", {{"data.bin", std::string(1000, 'x')}});
    ZipLimits limits;
    limits.max_total_bytes = 3500;
    ExtractionBudget budget(limits);
    for (int i = 0; i < 3; ++i) {
        const std::string dest = sb.tmp + "/" + std::to_string(i);
        fs::create_directories(dest);
        extract_zip(sb.files + "/a.zip", dest, "a.zip", budget);
    }
    EXPECT_EQ(budget.bytes_used(), 3000u);
    EXPECT_EQ(budget.entries_used(), 3u);
    const std::string dest = sb.tmp + "/3";
    fs::create_directories(dest);
    try {
        extract_zip(sb.files + "/a.zip", dest, "a.zip", budget);
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "a.zip: archive expands to 1000 bytes; with the 2.93 KiB already extracted in this run "
                               "that is more than the run's extraction limit of 3.42 KiB");
    }
    EXPECT_TRUE(master_test::Sandbox::listing(dest).empty());
    EXPECT_EQ(budget.bytes_used(), 3000u);
}

namespace {

std::uint32_t le32(const std::string& s, std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3])) << 24;
}
void put_le32(std::string& s, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s[at + i] = static_cast<char>((v >> (8 * i)) & 0xff);
}

// A zip of one deflated entry of `size` zero bytes (a few KiB per 10 MiB).
std::string zeros_zip(const std::string& path, std::size_t size) {
    master_test::write_zip(path, {{"bomb.bin", std::string(size, '\0')}});
    return master_test::read_text(path);
}

std::uint64_t bytes_below(const std::string& dir) {
    std::uint64_t n = 0;
    for (auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) n += e.file_size();
    return n;
}

}  // namespace

// An honest bomb declares its size in the central directory: refused before writing a byte.
TEST(ZipExtract, AZipBombIsRefusedFromItsDeclaredSizeBeforeWriting) {
    master_test::Sandbox sb;
    std::string zip = zeros_zip(sb.files + "/bomb.zip", 64u << 20);
    EXPECT_LT(zip.size(), 200000u) << "64 MiB of zeros deflate to a small file";
    ZipLimits limits;
    limits.max_total_bytes = 16u << 20;
    try {
        extract_zip(sb.files + "/bomb.zip", sb.tmp, "bomb.zip", limits);
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "bomb.zip: archive expands to 64 MiB, more than the run's extraction limit of 16 MiB");
    }
    EXPECT_EQ(bytes_below(sb.tmp), 0u);
}

// A lying bomb declares a small size in both headers and expands to far more: its data beyond the
// declared size is refused before it is written.
TEST(ZipExtract, AZipBombThatUnderstatesItsSizeWritesNoMoreThanItDeclares) {
    master_test::Sandbox sb;
    std::string zip = zeros_zip(sb.files + "/bomb.zip", 64u << 20);
    const std::uint32_t lie = 1000;
    ASSERT_EQ(le32(zip, 0), 0x04034b50u) << "local file header first";
    put_le32(zip, 22, lie);  // local header: uncompressed size
    std::size_t cd = zip.find(std::string("PK\x01\x02", 4));
    ASSERT_NE(cd, std::string::npos);
    put_le32(zip, cd + 24, lie);  // central directory: uncompressed size
    master_test::write_text(sb.files + "/liar.zip", zip);
    try {
        extract_zip(sb.files + "/liar.zip", sb.tmp, "liar.zip");  // the default 4 GiB limit
        FAIL() << "no exception";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("liar.zip: bomb.bin: ", 0), 0u) << what;
    }
    EXPECT_LE(bytes_below(sb.tmp), lie);
}
