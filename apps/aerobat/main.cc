// aerobat command-line entry point: all parsing and dispatch live in cli/app.h (apps/aerobat/cli/).
#include "cli/app.h"

int main(int argc, char** argv) { return aerobat::cli::run(argc, argv); }
