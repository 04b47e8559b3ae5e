#pragma once
// The granwave command line (interfaces.md "Command line"). Exit status: 0 success,
// 2 bad input or usage, 1 runtime failure.
namespace granwave {

int cli_main(int argc, char** argv);

}  // namespace granwave
