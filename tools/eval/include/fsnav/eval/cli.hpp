#pragma once
// fsnav-eval's command line (run, merge, stats, report, audit, compare), declared for the shared parser
// (fsnav/common/command_line.hpp); main.cpp only calls it.

namespace fsnav::eval {

// Parses argv and runs the command. Exit status: 0 done (or the usage printed for --help, -h
// or `help`), 1 the command failed, 2 a usage error: the line, or arguments the command finds
// inconsistent (--set with --episodes, a bad --shard).
int run_eval_cli(int argc, char** argv);

}  // namespace fsnav::eval
