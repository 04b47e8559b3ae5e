// granwave: sound propagation in dry granular materials. See docs/user-guide.md.
#include "granwave/run/cli.hpp"

int main(int argc, char** argv) { return granwave::cli_main(argc, argv); }
