// aerobat command-line entry point: all parsing and dispatch live in the library (cli/app.h).
#include "cli/app.h"

int main(int argc, char** argv) { return aerobat::cli::run(argc, argv); }
