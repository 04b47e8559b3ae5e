// The claim on an output path (granwave/io/output_claim.hpp): one holder at a time, the
// holder named to the refused, the lock file gone afterwards, a stale one taken over.
#include "granwave/io/output_claim.hpp"

#include <fstream>

#include "io_test_support.hpp"

namespace granwave {
namespace {

using OutputClaimTest = io_test::ScratchDirectoryTest;

TEST_F(OutputClaimTest, OneHolderAtATime) {
  const std::string out = file("run.h5");
  {
    const OutputClaim first(out);
    ASSERT_EQ(first.state(), OutputClaim::State::held) << first.reason();
    EXPECT_TRUE(std::filesystem::exists(out + ".lock"));
    // flock locks belong to the open file, so a second open in this process conflicts
    // exactly as another process would.
    const OutputClaim second(out);
    EXPECT_EQ(second.state(), OutputClaim::State::refused);
    EXPECT_NE(second.reason().find(out + " is being written by pid " + std::to_string(::getpid())),
              std::string::npos)
        << second.reason();
    EXPECT_FALSE(std::filesystem::exists(out)) << "a claim writes nothing but the lock file";
  }
  EXPECT_FALSE(std::filesystem::exists(out + ".lock"));
  const OutputClaim again(out);
  EXPECT_EQ(again.state(), OutputClaim::State::held) << again.reason();
}

TEST_F(OutputClaimTest, LockFileOfAKilledHolderIsTakenOver) {
  const std::string out = file("run.h5");
  std::ofstream(out + ".lock") << "pid 1 on gone\n";  // no process holds its lock
  const OutputClaim claim(out);
  EXPECT_EQ(claim.state(), OutputClaim::State::held) << claim.reason();
}

TEST_F(OutputClaimTest, MovedClaimStaysHeld) {
  const std::string out = file("run.h5");
  OutputClaim moved;
  {
    OutputClaim claim(out);
    moved = std::move(claim);
  }
  EXPECT_EQ(OutputClaim(out).state(), OutputClaim::State::refused);
}

TEST_F(OutputClaimTest, MissingFolderIsMade) {
  const OutputClaim claim(file("deeper/still/run.h5"));
  EXPECT_EQ(claim.state(), OutputClaim::State::held) << claim.reason();
}

TEST_F(OutputClaimTest, SameFileThroughLinks) {
  const std::string input = file("in.toml");
  std::ofstream(input) << "x = 1\n";
  std::filesystem::create_symlink(input, file("soft.toml"));
  std::filesystem::create_hard_link(input, file("hard.toml"));
  EXPECT_TRUE(same_file(input, file("soft.toml")));
  EXPECT_TRUE(same_file(input, file("hard.toml")));
  EXPECT_TRUE(same_file(input, file("./in.toml")));
  EXPECT_TRUE(same_file(file("new.h5"), file("sub/../new.h5")));  // neither exists yet
  EXPECT_FALSE(same_file(input, file("other.toml")));
}

}  // namespace
}  // namespace granwave
