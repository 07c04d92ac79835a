// A TRANSIENT_LOCAL late joiner receives the last N samples of each instance.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/topics.hpp"
#include "peer.hpp"

namespace {

using namespace std::chrono_literals;

TEST(Durability, LateJoinerGetsLastNSamplesOfEachInstance) {
  const fsnav::dds::TopicSpec<fsnav_msg_EpisodeSpec> topic{"fsnav/test/late_joiner",
                                                           {fsnav::dds::QosProfile::State, 4}};
  fsnav::dds::Participant writer_side(17, "writer");
  fsnav::dds::Writer<fsnav_msg_EpisodeSpec> writer(writer_side, topic);
  for (int step = 0; step < 10; ++step) {
    for (const char* episode : {"a", "b"}) {
      fsnav::dds::Sample<fsnav_msg_EpisodeSpec> spec;
      fsnav::dds::assign(spec->episode_id, episode);
      spec->step = step;
      writer.write(spec);
    }
  }

  fsnav::dds::Participant reader_side(17, "late");
  fsnav::dds::Reader<fsnav_msg_EpisodeSpec> reader(reader_side, topic);
  std::map<std::string, std::vector<int>> steps;
  fsnav_test::eventually(
      [&] {
        for (auto& r : reader.take_all()) steps[r.data->episode_id].push_back(r.data->step);
        return steps["a"].size() >= 4 && steps["b"].size() >= 4;
      },
      5000ms);
  EXPECT_EQ(steps["a"], (std::vector<int>{6, 7, 8, 9}));
  EXPECT_EQ(steps["b"], (std::vector<int>{6, 7, 8, 9}));
}

}  // namespace
