// bench_stack's reading of /proc/<pid>/stat: the CPU of each service it charges.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "process_cpu.hpp"

namespace fsnav::bench {
namespace {

// A stat line with the fields bench_stack reads: ppid 7, utime 120, stime 30, starttime 9999.
std::string stat_line(const std::string& comm) {
  return "4242 (" + comm + ") S 7 4242 4242 0 -1 4194560 100 0 0 0 120 30 0 0 20 0 3 0 9999 1000 200";
}

TEST(ProcStat, ReadsPidParentCpuAndStart) {
  const auto stat = parse_proc_stat(stat_line("sim_bridge"));
  ASSERT_TRUE(stat);
  EXPECT_EQ(stat->pid, 4242);
  EXPECT_EQ(stat->comm, "sim_bridge");
  EXPECT_EQ(stat->ppid, 7);
  EXPECT_EQ(stat->cpu_ticks, 150u);
  EXPECT_EQ(stat->start_ticks, 9999u);
}

TEST(ProcStat, CommMayHoldSpacesAndParentheses) {
  const auto stat = parse_proc_stat(stat_line("a (b) c"));
  ASSERT_TRUE(stat);
  EXPECT_EQ(stat->comm, "a (b) c");
  EXPECT_EQ(stat->cpu_ticks, 150u);
}

TEST(ProcStat, MalformedLinesAreRefused) {
  EXPECT_FALSE(parse_proc_stat(""));
  EXPECT_FALSE(parse_proc_stat("4242 sim_bridge S 7"));
  EXPECT_FALSE(parse_proc_stat("4242 (sim_bridge) S 7 1 2"));  // cut short
  EXPECT_FALSE(parse_proc_stat("(sim_bridge) S 7 4242 4242 0 -1 4194560 100 0 0 0 120 30 0 0 20 0 3 0 9999 1 2"));
}

TEST(ProcStat, ReadsThisProcess) {
  std::ifstream in("/proc/self/stat");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const auto stat = parse_proc_stat(line);
  ASSERT_TRUE(stat);
  EXPECT_EQ(stat->pid, ::getpid());
  EXPECT_EQ(stat->ppid, ::getppid());
}

TEST(ServiceLabel, NamesTheSixServicesByTheirTruncatedComm) {
  EXPECT_STREQ(service_label("sim_bridge"), "sim");
  EXPECT_STREQ(service_label("reactive_base"), "base");
  EXPECT_STREQ(service_label("memory_store"), "memory");
  EXPECT_STREQ(service_label("verification_ga"), "gate");  // the kernel keeps 15 characters
  EXPECT_STREQ(service_label("deliberator"), "delib");
  EXPECT_STREQ(service_label("vlm_proxy"), "proxy");
  EXPECT_EQ(service_label("fsnav-eval"), nullptr);
  EXPECT_EQ(service_label(""), nullptr);
  EXPECT_EQ(service_label("sim"), nullptr);
}

}  // namespace
}  // namespace fsnav::bench
