// Replays: a trace worked out by hand from the authors' rules (docs/rules.md), and
// the action CSV's error messages, each naming file:line:column and the column.
#include "app/replay.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/paper_field.h"

namespace fieldcov::app {
namespace {

using env::Action;

// Six free cells, two robots on the top row:
//   col 0 1 2 3 4
//   row 0 # # # # #
//   row 1 # 1 . 2 #
//   row 2 # . . . #
//   row 3 # # # # #
constexpr const char* kTwoRooms =
    "#####\n"
    "#1.2#\n"
    "#...#\n"
    "#####\n";

// Robot 1 moves before robot 2 in every step; cells are (col,row).
constexpr const char* kHandActions =
    "step,robot,action\n"
    "1,1,up\n"
    "1,2,left\n"
    "2,1,right\n"
    "2,2,down\n"
    "3,1,right\n"
    "3,2,up\n"
    "4,1,right\n"
    "4,2,up\n"
    "5,1,down\n"
    "5,2,left\n"
    "6,1,left\n"
    "6,2,down\n"
    // Coverage is complete after step 6: these must leave no trace.
    "7,1,down\n"
    "7,2,right\n"
    "8,1,up\n"
    "8,2,up\n";

// Visit counts v(c,r); start cells (1,1) and (3,1) begin covered with v = 1.
constexpr const char* kHandTrace =
    "step,robot,action,col,row,reward,done\n"
    "0,1,,1,1,,0\n"
    "0,2,,3,1,,0\n"
    // Step 1. R1 up into the wall ring: refused, scored on its own cell, -v(1,1) = -1, v -> 2.
    // R2 left to (2,1), uncovered: +10, v(2,1) = 1.
    "1,1,up,1,1,-1,0\n"
    "1,2,left,2,1,10,0\n"
    // Step 2. R1 right into (2,1), where R2 still stands (R2 moves later): refused, -v(1,1) = -2,
    // v -> 3. R2 down to (2,2), uncovered: +10, v(2,2) = 1.
    "2,1,right,1,1,-2,0\n"
    "2,2,down,2,2,10,0\n"
    // Step 3. R1 right to (2,1), free now and covered: -v(2,1) = -1, v -> 2.
    // R2 up into (2,1), which R1 has just entered: refused, -v(2,2) = -1, v -> 2.
    "3,1,right,2,1,-1,0\n"
    "3,2,up,2,2,-1,0\n"
    // Step 4. R1 right to (3,1), R2's start: -v(3,1) = -1, v -> 2.
    // R2 up into (2,1), vacated by R1 earlier in this step: allowed, -v(2,1) = -2, v -> 3.
    "4,1,right,3,1,-1,0\n"
    "4,2,up,2,1,-2,0\n"
    // Step 5. R1 down to (3,2), uncovered: +10. R2 left to (1,1): -v(1,1) = -3, v -> 4.
    // Only (1,2) is left uncovered.
    "5,1,down,3,2,10,0\n"
    "5,2,left,1,1,-3,0\n"
    // Step 6. R1 left to (2,2): -v(2,2) = -2. R2 down to (1,2), the last uncovered cell: +10,
    // and the episode ends: done = 1 on both rows; steps 7 and 8 are ignored.
    "6,1,left,2,2,-2,1\n"
    "6,2,down,1,2,10,1\n";

env::GridWorld two_robot_world(const std::string& extra = "") {
  return env::GridWorld(testing::map_scenario(kTwoRooms, "[robots]\ncount = 2\n" + extra));
}

TEST(Replay, HandWorkedTrace) {
  const env::GridWorld world = two_robot_world();
  ASSERT_EQ(world.robots(), 2);
  ASSERT_EQ(world.target_cells(), 6);
  const ActionScript script = parse_action_csv(kHandActions, "hand.csv", 2, world.actions());
  ASSERT_EQ(script.size(), 8u);
  EXPECT_EQ(replay_trace(world, script), kHandTrace);
}

TEST(Replay, EmptyScriptGivesOnlyTheStartRows) {
  const env::GridWorld world = two_robot_world();
  EXPECT_EQ(replay_trace(world, parse_action_csv("step,robot,action\n", "a.csv", 2, 4)),
            "step,robot,action,col,row,reward,done\n0,1,,1,1,,0\n0,2,,3,1,,0\n");
}

TEST(Replay, DiagonalsWithEightActions) {
  const env::GridWorld world = two_robot_world("actions = 8\n");
  ASSERT_EQ(world.actions(), 8);
  const ActionScript script =
      parse_action_csv("step,robot,action\n1,1,down_right\n1,2,down_left\n", "a.csv", 2, 8);
  // R1 (1,1) -> (2,2), uncovered: +10. R2 (3,1) -> (2,2), now held by R1: refused, -1.
  EXPECT_EQ(replay_trace(world, script),
            "step,robot,action,col,row,reward,done\n"
            "0,1,,1,1,,0\n"
            "0,2,,3,1,,0\n"
            "1,1,down_right,2,2,10,0\n"
            "1,2,down_left,3,1,-1,0\n");
}

// --- parse_action_csv ---

constexpr const char* kHeader = "step,robot,action\n";

// The message of the InputError that parsing `text` throws, or "" when it parses.
std::string parse_error(const std::string& text, int robots = 2, int actions = 4) {
  try {
    parse_action_csv(text, "acts.csv", robots, actions);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ActionCsv, RowsInAnyOrder) {
  // Robot-major order, spaces around fields: the same script as step-major order.
  const ActionScript a = parse_action_csv(
      std::string(kHeader) + "1,1,left\n2, 1 ,up\n1,2,right\n2,2, down\n", "a.csv", 2, 4);
  const ActionScript b = parse_action_csv(
      std::string(kHeader) + "1,1,left\n1,2,right\n2,1,up\n2,2,down\n", "b.csv", 2, 4);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, (ActionScript{{Action::Left, Action::Right}, {Action::Up, Action::Down}}));
}

TEST(ActionCsv, CrlfAndBlankLinesAccepted) {
  const ActionScript crlf = parse_action_csv(
      "step,robot,action\r\n\r\n1,1,left\r\n1,2,up\r\n   \r\n\n2,1,right\r\n2,2,down\r\n\r\n",
      "crlf.csv", 2, 4);
  EXPECT_EQ(crlf, (ActionScript{{Action::Left, Action::Up}, {Action::Right, Action::Down}}));
}

TEST(ActionCsv, BlankLinesDoNotShiftLineNumbers) {
  EXPECT_EQ(parse_error("step,robot,action\r\n\r\n\r\n1,1,jump\r\n"),
            "acts.csv:4:5: action: expected one of left, up, right, down, got 'jump'");
}

TEST(ActionCsv, BadHeader) {
  const std::string msg = parse_error("step,robot,act\n1,1,left\n1,2,left\n");
  EXPECT_EQ(msg, "acts.csv:1:1: header: expected 'step,robot,action', got 'step,robot,act'");
  // Data without a header is a bad header too.
  EXPECT_NE(parse_error("1,1,left\n1,2,left\n").find("acts.csv:1:1: header:"), std::string::npos);
}

TEST(ActionCsv, WrongColumnCount) {
  EXPECT_EQ(parse_error(std::string(kHeader) + "1,1\n"),
            "acts.csv:2:1: row: expected 3 columns (step,robot,action), got 2 columns");
  EXPECT_NE(parse_error(std::string(kHeader) + "1,1,left,4\n").find("acts.csv:2:1: row:"),
            std::string::npos);
}

TEST(ActionCsv, NonIntegerStep) {
  const std::string body = std::string(kHeader) + "1,1,left\n1,2,left\n";
  EXPECT_EQ(parse_error(body + "two,1,up\n"),
            "acts.csv:4:1: step: expected a positive integer, got 'two'");
  EXPECT_EQ(parse_error(body + "1.5,1,up\n"),
            "acts.csv:4:1: step: expected a positive integer, got '1.5'");
  EXPECT_EQ(parse_error(body + "0,1,up\n"),
            "acts.csv:4:1: step: expected a positive integer, got '0'");
  EXPECT_EQ(parse_error(body + "-1,1,up\n"),
            "acts.csv:4:1: step: expected a positive integer, got '-1'");
  EXPECT_EQ(parse_error(body + ",1,up\n"),
            "acts.csv:4:1: step: expected a positive integer, got ''");
}

TEST(ActionCsv, NonIntegerRobot) {
  EXPECT_EQ(parse_error(std::string(kHeader) + "1,r1,left\n"),
            "acts.csv:2:3: robot: expected a positive integer, got 'r1'");
}

TEST(ActionCsv, RobotOutOfRange) {
  EXPECT_EQ(parse_error(std::string(kHeader) + "1,1,left\n1,3,left\n"),
            "acts.csv:3:3: robot: expected 1..2, got 3");
  EXPECT_EQ(parse_error(std::string(kHeader) + "1,0,left\n"),
            "acts.csv:2:3: robot: expected a positive integer, got '0'");
}

TEST(ActionCsv, UnknownAction) {
  EXPECT_EQ(parse_error(std::string(kHeader) + "1,1,left\n1,2,jump\n"),
            "acts.csv:3:5: action: expected one of left, up, right, down, got 'jump'");
  // Names are exact: no upper case.
  EXPECT_NE(parse_error(std::string(kHeader) + "1,1,Left\n").find("acts.csv:2:5: action:"),
            std::string::npos);
}

TEST(ActionCsv, DiagonalNeedsEightActions) {
  const std::string text = std::string(kHeader) + "1,1,up_left\n1,2,down_right\n";
  EXPECT_EQ(parse_error(text, 2, 4),
            "acts.csv:2:5: action: expected one of left, up, right, down, got 'up_left' (diagonals "
            "need robots.actions = 8)");
  EXPECT_EQ(parse_error(text, 2, 8), "");
  EXPECT_EQ(parse_action_csv(text, "acts.csv", 2, 8),
            (ActionScript{{Action::UpLeft, Action::DownRight}}));
  EXPECT_EQ(parse_error(std::string(kHeader) + "1,1,sideways\n", 2, 8),
            "acts.csv:2:5: action: expected one of left, up, right, down, up_left, up_right, "
            "down_left, down_right, got 'sideways'");
}

TEST(ActionCsv, DuplicateStepAndRobot) {
  EXPECT_EQ(parse_error(std::string(kHeader) + "1,1,left\n1,2,up\n1,1,right\n"),
            "acts.csv:4:1: step: step 1 robot 1 given twice (first on line 2)");
}

TEST(ActionCsv, MissingRobotRow) {
  // Step 2 has robot 1 only: the error points at step 2's row.
  EXPECT_EQ(parse_error(std::string(kHeader) + "1,1,left\n1,2,up\n2,1,right\n"),
            "acts.csv:4:1: step: step 2 has no action for robot 2 (every robot needs one row per "
            "step)");
}

TEST(ActionCsv, MissingStep) {
  // Step 2 has no rows at all: the error points at the first row after the gap.
  EXPECT_EQ(
      parse_error(std::string(kHeader) + "1,1,left\n1,2,up\n3,1,right\n3,2,down\n"),
      "acts.csv:4:1: step: step 2 has no action for robot 1 (every robot needs one row per step)");
}

TEST(ActionCsv, StepBeyondTheRowCountIsRejectedWithoutAllocating) {
  // A typo such as 999999999 would otherwise size the script to a billion steps.
  EXPECT_EQ(parse_error(std::string(kHeader) + "1,1,left\n1,2,up\n999999999,1,right\n"),
            "acts.csv:4:1: step: expected at most 3 (the file's row count), got 999999999");
  EXPECT_EQ(parse_error(std::string(kHeader) + "1,1,left\n1,2,up\n1000000000,1,right\n"),
            "acts.csv:4:1: step: expected a positive integer, got '1000000000'");
}

TEST(ActionCsv, EmptyFile) {
  EXPECT_EQ(parse_error(""),
            "acts.csv:1:1: header: expected 'step,robot,action', got an empty file");
  EXPECT_EQ(parse_error("\n  \r\n\n"),
            "acts.csv:1:1: header: expected 'step,robot,action', got an empty file");
}

TEST(ActionCsv, ErrorCarriesTheColumnKey) {
  try {
    parse_action_csv(std::string(kHeader) + "1,7,left\n", "acts.csv", 2, 4);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "robot");
    EXPECT_EQ(e.where().file, "acts.csv");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 3);
  }
}

}  // namespace
}  // namespace fieldcov::app
