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
        EXPECT_STREQ(e.what(), "a.zip: g.txt: archive expands to more than 500 bytes (limit)");
    }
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
