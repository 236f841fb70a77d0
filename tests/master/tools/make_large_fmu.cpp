// Writes a Feedthrough FMU whose modelDescription.xml has N extra variables (see
// master_test::large_model_description), for measuring rotorsim-master on big model descriptions:
//   master_make_large_fmu 400000 /tmp/large.fmu && /usr/bin/time -v rotorsim-master run /tmp/large.fmu
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../test_support.hpp"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s EXTRA_VARIABLES OUT.fmu\n", argv[0]);
        return 2;
    }
    const std::string xml = master_test::large_model_description(std::strtoul(argv[1], nullptr, 10));
    master_test::write_fmu(argv[2], xml, "Feedthrough", "Feedthrough");
    std::printf("%s: modelDescription.xml %zu bytes\n", argv[2], xml.size());
    return 0;
}
