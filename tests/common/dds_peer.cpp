// The other process of the multi-process DDS tests.
//   dds_peer DOMAIN echo            republishes every test type from to_peer/* on from_peer/*
//   dds_peer DOMAIN heartbeat       writes the heartbeat topic every 100 ms
//   dds_peer DOMAIN replier         answers test requests (context = "reply to <request_id>")
//   dds_peer DOMAIN silent-replier  takes test requests and never answers (prints "took <id>")
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/shutdown.hpp"
#include "test_topics.hpp"

namespace {

struct EchoBase {
  virtual ~EchoBase() = default;
  virtual void pump() = 0;
};

template <class T>
struct Echo : EchoBase {
  Echo(const fsnav::dds::Participant& p) : in(p, fsnav_test::echo_topic<T>("to")), out(p, fsnav_test::echo_topic<T>("from")) {}
  void pump() override {
    for (auto& r : in.take()) out.write(r.data);
  }
  fsnav::dds::Reader<T> in;
  fsnav::dds::Writer<T> out;
};

void run_echo(const fsnav::dds::Participant& p) {
  std::vector<std::unique_ptr<EchoBase>> echoes;
#define FSNAV_ECHO(T) echoes.push_back(std::make_unique<Echo<fsnav_msg_##T>>(p));
  FSNAV_FOR_EACH_MESSAGE(FSNAV_ECHO)
#undef FSNAV_ECHO
  while (!fsnav::ShutdownSignal::requested()) {
    for (auto& e : echoes) e->pump();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void run_heartbeat(const fsnav::dds::Participant& p) {
  fsnav::dds::Writer<fsnav_msg_Clock> writer(p, fsnav_test::kHeartbeat);
  fsnav_msg_Clock beat{};
  while (!fsnav::ShutdownSignal::requested()) {
    beat.sim_time_s += 0.1;
    writer.write(beat);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

void run_replier(const fsnav::dds::Participant& p, bool answer) {
  fsnav::dds::Replier<fsnav_msg_MemoryQuery, fsnav_msg_MemoryReply> replier(p, fsnav_test::kTestRequest,
                                                                           fsnav_test::kTestReply);
  while (!fsnav::ShutdownSignal::requested()) {
    replier.requests().wait(std::chrono::milliseconds(50));
    for (auto& request : replier.take_requests()) {
      if (!answer) {
        // What a test waits for before it kills the replier: this request arrived.
        std::printf("took %s\n", request.data->request_id);
        std::fflush(stdout);
        continue;
      }
      fsnav::dds::Sample<fsnav_msg_MemoryReply> reply;
      fsnav::dds::assign(reply->step_context, std::string("reply to ") + request.data->request_id);
      replier.reply(*request.data, *reply);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: dds_peer DOMAIN echo|heartbeat|replier|silent-replier\n");
    return 2;
  }
  fsnav::ShutdownSignal::install();
  fsnav::dds::Participant participant(std::stoi(argv[1]), "dds_peer");
  const std::string mode = argv[2];
  if (mode == "echo") run_echo(participant);
  else if (mode == "heartbeat") run_heartbeat(participant);
  else if (mode == "replier") run_replier(participant, true);
  else if (mode == "silent-replier") run_replier(participant, false);
  else return 2;
  return 0;
}
