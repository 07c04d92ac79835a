// fsnav-eval: runs episodes and ablations on the stack, merges shards, prints the paper's
// statistics and writes the report. `fsnav-eval --help` lists the commands (src/cli.cpp).
#include "fsnav/eval/cli.hpp"

int main(int argc, char** argv) { return fsnav::eval::run_eval_cli(argc, argv); }
