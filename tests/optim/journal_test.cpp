// Journal: entries survive a reopen; a truncated last line is dropped and the file cut back;
// a damaged line elsewhere and a journal of another study are errors naming the line or field;
// the side file of a killed batch is taken in on resume, without repeating what is journaled.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"
#include "optim/journal.hpp"
#include "support/temp_folder.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

class JournalTest : public ::testing::Test {
 protected:
  const nlohmann::json identity_ = {{"class", "car"}, {"train", {"0000", "0002"}}};
  const JournalEntry first_{"train", std::nullopt, {{0.5, 0.4, 0.6, 0.3, 0.55}, {}}, 0.01};
  const JournalEntry second_{
      "train", std::vector<double>{2, 0.1 + 0.2}, {{0.51, 0.41, 0.61, 0.31, 0.56}, {}}, 0.02};
  const test::TempFolder dir_{"journal"};
  // In a folder that does not exist yet: the journal makes it.
  const std::string path_ = (dir_ / "study/journal.jsonl").string();
};

TEST_F(JournalTest, EntriesSurviveReopeningExactly) {
  {
    auto j = Journal::create(path_, identity_);
    j.append(first_);
    j.append(second_);
  }
  auto j = Journal::resume(path_, identity_);
  ASSERT_EQ(j.entries().size(), 2u);
  EXPECT_EQ(j.entries()[0], first_);
  EXPECT_EQ(j.entries()[1], second_);  // 0.1 + 0.2 round-trips bit for bit
  j.append(first_);
  EXPECT_EQ(Journal::resume(path_, identity_).entries().size(), 3u);
}

TEST_F(JournalTest, TruncatedLastLineIsDropped) {
  {
    auto j = Journal::create(path_, identity_);
    j.append(first_);
    j.append(second_);
  }
  const std::string full = read_text_file(path_);
  const std::size_t cut = full.size() - 15;  // in the middle of the second entry
  fs::resize_file(path_, cut);
  {
    auto j = Journal::resume(path_, identity_);
    ASSERT_EQ(j.entries().size(), 1u);
    EXPECT_EQ(j.entries()[0], first_);
    j.append(second_);
  }
  EXPECT_EQ(read_text_file(path_), full);  // the tail was cut and written again whole
}

TEST_F(JournalTest, IntactLastLineWithoutNewlineIsKept) {
  {
    auto j = Journal::create(path_, identity_);
    j.append(first_);
  }
  fs::resize_file(path_, fs::file_size(path_) - 1);  // lose only the newline
  {
    auto j = Journal::resume(path_, identity_);
    ASSERT_EQ(j.entries().size(), 1u);
    j.append(second_);
  }
  EXPECT_EQ(Journal::resume(path_, identity_).entries().size(), 2u);
}

TEST_F(JournalTest, DamagedMiddleLineNamesTheLine) {
  {
    auto j = Journal::create(path_, identity_);
    j.append(first_);
    j.append(second_);
  }
  std::string text = read_text_file(path_);
  text.replace(text.find("\"stage\":\"train\""), 5, "XXXXX");  // line 2 is no longer JSON
  std::ofstream(path_, std::ios::binary) << text;
  try {
    Journal::resume(path_, identity_);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "2");
    EXPECT_NE(std::string(e.what()).find(path_ + ":2"), std::string::npos) << e.what();
  }
}

TEST_F(JournalTest, ADifferentStudyIsRefused) {
  { Journal::create(path_, identity_); }
  auto other = identity_;
  other["class"] = "pedestrian";
  try {
    Journal::resume(path_, other);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "class");
    EXPECT_NE(std::string(e.what()).find("different study"), std::string::npos) << e.what();
  }
}

TEST_F(JournalTest, ResumeWithoutAJournalStartsOne) {
  {
    auto j = Journal::resume(path_, identity_);
    EXPECT_TRUE(j.entries().empty());
    j.append(first_);
  }
  EXPECT_EQ(Journal::resume(path_, identity_).entries().size(), 1u);
}

TEST_F(JournalTest, AKilledBatchsSideFileIsTakenInOnResume) {
  const JournalEntry third{
      "holdout", std::vector<double>{1}, {{0.2, 0.2, 0.2, 0.2, 0.2}, {}}, 0.03};
  const std::string side = Journal::in_flight_path(path_);
  {
    auto j = Journal::create(path_, identity_);
    j.append(first_);
    j.append_in_flight(first_);  // also absorbed before the kill: not repeated
    j.append_in_flight(second_);
    j.append_in_flight(third);
    EXPECT_TRUE(fs::exists(side));
  }
  fs::resize_file(side, fs::file_size(side) - 10);  // killed while writing `third`
  {
    auto j = Journal::resume(path_, identity_);
    ASSERT_EQ(j.entries().size(), 2u);
    EXPECT_EQ(j.entries()[0], first_);
    EXPECT_EQ(j.entries()[1], second_);
    EXPECT_FALSE(fs::exists(side));
  }
  auto j = Journal::resume(path_, identity_);  // the journal itself now holds second_
  ASSERT_EQ(j.entries().size(), 2u);
  EXPECT_EQ(j.entries()[1], second_);
  // A settled batch leaves no side file.
  j.append_in_flight(third);
  j.settle_in_flight();
  EXPECT_FALSE(fs::exists(side));
  EXPECT_EQ(Journal::resume(path_, identity_).entries().size(), 2u);
}

TEST_F(JournalTest, ASideFileOfAnotherStudyIsRefusedAndANewJournalRemovesIt) {
  const std::string side = Journal::in_flight_path(path_);
  {
    auto j = Journal::create(path_, identity_);
    j.append(first_);
  }
  {
    auto other = Journal::create((dir_ / "other.jsonl").string(), {{"class", "cyclist"}});
    other.append_in_flight(second_);
    fs::rename(Journal::in_flight_path((dir_ / "other.jsonl").string()), side);
  }
  try {
    Journal::resume(path_, identity_);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), side);
    EXPECT_EQ(e.where(), "1");
    EXPECT_EQ(e.field(), "class");
  }
  Journal::create(path_, identity_);
  EXPECT_FALSE(fs::exists(side));
}

}  // namespace
}  // namespace motbench
