#include "cli/commands.hpp"

int main(int argc, char** argv) { return shadowfit::cli::runMain(argc, argv); }
