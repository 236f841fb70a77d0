#include "master/cli.hpp"

int main(int argc, char** argv) { return rotorsim::master::run_cli(argc, argv); }
