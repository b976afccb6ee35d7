// The procedure's steps, events.yaml written and read back, and the events matched to the steps.
#include "scenarios/procedure_events.h"

#include <gtest/gtest.h>

#include <fstream>

#include "dataset/dataset.h"

namespace rigidcal::scenarios {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "rigidcal_procedure_events_test";
  fs::create_directories(dir);
  return dir / name;
}

void Write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

std::vector<ProcedureEvent> EventsOf(const std::vector<ProcedureStep>& steps) {
  std::vector<ProcedureEvent> events;
  for (size_t i = 0; i < steps.size(); ++i)
    events.push_back({steps[i].Label(), 1765930000 + static_cast<std::int64_t>(i), 5});
  return events;
}

TEST(ProcedureEventsTest, TheStepsAreEachArmsDotsAndAboveThenTheCaptures) {
  const auto config = rig::ros_backend::DefaultRecordConfig();
  const std::vector<ProcedureStep> steps = ProcedureSteps(config);
  const size_t captures = 1 + config.ecm_further_jp.size();
  ASSERT_EQ(steps.size(), 27 + captures);  // 8 dots and above, per arm
  EXPECT_EQ(steps[0].Label(), "PSM1 dot 1");
  EXPECT_EQ(steps[8].Label(), "PSM1 above");
  EXPECT_EQ(steps[9].Label(), "PSM2 dot 1");
  EXPECT_EQ(steps[26].Label(), "ECM above");
  EXPECT_EQ(steps[27].Label(), "ECM capture 0");
  EXPECT_EQ(steps.back().Label(), "ECM capture " + std::to_string(captures - 1));
  EXPECT_NE(steps[26].Instruction().find("adapter"), std::string::npos);
}

TEST(ProcedureEventsTest, WrittenAndReadBackToTheNanosecond) {
  auto events = EventsOf(ProcedureSteps(rig::ros_backend::DefaultRecordConfig()));
  events[3].nanosec = 999999999;
  const fs::path file = Scratch("roundtrip.yaml");
  Write(file,
        EventsYaml({{"generator", "rigidcal guide"}, {"config_file", "a \"b\".yaml"}}, events));
  const std::vector<ProcedureEvent> read = LoadEvents(file);
  ASSERT_EQ(read.size(), events.size());
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].step, events[i].step);
    EXPECT_EQ(read[i].sec, events[i].sec);
    EXPECT_EQ(read[i].nanosec, events[i].nanosec);
  }
  EXPECT_TRUE(
      WhyEventsDoNotMatch(ProcedureSteps(rig::ros_backend::DefaultRecordConfig()), read).empty());
}

TEST(ProcedureEventsTest, RefusesMalformedFilesNamingTheEvent) {
  const auto expect_refused = [](const std::string& name, const std::string& text,
                                 const std::string& says) {
    const fs::path file = Scratch(name);
    Write(file, text);
    try {
      LoadEvents(file);
      ADD_FAILURE() << name << ": read";
    } catch (const dataset::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << name << ": " << e.what();
    }
  };
  expect_refused("no_list.yaml", "generator: x\n", "no 'events' list");
  expect_refused("no_sec.yaml", "events:\n  - {step: PSM1 dot 1, nanosec: 3}\n",
                 "event 1: needs step, sec and nanosec");
  expect_refused("nanosec.yaml", "events:\n  - {step: PSM1 dot 1, sec: 5, nanosec: 1000000000}\n",
                 "event 1 (PSM1 dot 1): nanosec 1000000000");
  expect_refused("text.yaml", "events:\n  - {step: PSM1 dot 1, sec: soon, nanosec: 0}\n",
                 "whole numbers");
  expect_refused("backwards.yaml",
                 "events:\n  - {step: PSM1 dot 1, sec: 9, nanosec: 0}\n"
                 "  - {step: PSM1 dot 2, sec: 8, nanosec: 0}\n",
                 "event 2 (PSM1 dot 2) is stamped before the event before it (PSM1 dot 1)");
  EXPECT_THROW(LoadEvents(Scratch("absent.yaml")), dataset::InputError);
}

TEST(ProcedureEventsTest, SaysWhichStepsLackAnEventAndWhichEventsAreOfNoStep) {
  const auto steps = ProcedureSteps(rig::ros_backend::DefaultRecordConfig());
  auto events = EventsOf(steps);
  events.erase(events.begin() + 4);  // PSM1 dot 5
  events[0].step = "PSM3 dot 1";
  std::swap(events[10].step, events[11].step);
  const std::vector<std::string> why = WhyEventsDoNotMatch(steps, events);
  const std::string all = ::testing::PrintToString(why);
  EXPECT_NE(all.find("event 'PSM3 dot 1': not a step"), std::string::npos) << all;
  EXPECT_NE(all.find("no event for PSM1 dot 1, PSM1 dot 5"), std::string::npos) << all;
  EXPECT_NE(all.find("out of the procedure's order"), std::string::npos) << all;
  events = EventsOf(steps);
  events[5].step = events[4].step;
  EXPECT_NE(::testing::PrintToString(WhyEventsDoNotMatch(steps, events)).find("more than once"),
            std::string::npos);
}

}  // namespace
}  // namespace rigidcal::scenarios
