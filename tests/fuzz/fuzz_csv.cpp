// libFuzzer target: master/csv_compare.hpp parse_csv (read_csv is parse_csv of the file's text)
// and compare_csv of the parsed table against itself (the reference CSV is untrusted too).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "master/csv_compare.hpp"
#include "master/model_description.hpp"

using namespace rotorsim::master;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        CsvTable t = parse_csv(text, "fuzz.csv");
        // What a successful parse promises compare_csv: a header and rectangular rows.
        if (t.columns.empty()) std::abort();
        for (const auto& r : t.rows)
            if (r.size() != t.columns.size()) std::abort();
        CompareResult r = compare_csv(t, t, 1e-6, 1e-9);
        if (!r.ok && r.message.empty()) std::abort();
    } catch (const InputError&) {
    }
    return 0;
}
