// The rcac executable: everything is in rcac_cli_lib (cli/src), so the unit tests can call it too.
#include "rcac/cli/app.hpp"

int main(int argc, char** argv) { return rcac::cli::main(argc, argv); }
