#include "task_sequence.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace task_sequencer;

namespace {

// A scene as vision reports it: a blue ball, a blue cube and the magenta basket.
std::vector<SeenObject> scene() {
  const auto object = [](double x, int colour, double roundness, Position root) {
    SeenObject o;
    o.image_x = x, o.image_y = 0.5, o.colour = colour, o.roundness = roundness, o.area = 300;
    o.depth = 0.4;
    o.root = root;
    return o;
  };
  return {object(0.40, 3, 0.93, {0.34, 0.02, -0.03}), object(0.55, 3, 0.80, {0.27, -0.08, -0.04}),
          object(0.75, 4, 0.70, {0.30, -0.27, -0.05})};
}

// The gaze centred on the object at image_x `x` (every other object is off-centre).
Gaze centred_on(double x) {
  return {true, (x - 0.5) * 0, 0};
}

struct Rig {
  TaskSequence sequence{SequencerSettings{}};
  double t = 0;
  std::vector<Actions> actions;

  // One tick at 100 Hz; the scene is shifted so that the object at `fixated_x` is centred.
  Actions tick(Perception in, std::optional<double> fixated_x = std::nullopt) {
    t += 0.01;
    in.time = t;
    if (fixated_x) {
      auto objects = scene();
      for (auto& o : objects) o.image_x += 0.5 - *fixated_x;
      in.objects = objects;
      in.gaze = centred_on(0.5);
    }
    actions.push_back(sequence.update(in));
    return actions.back();
  }
  void ticks(int n, const Perception& in, std::optional<double> fixated_x = std::nullopt) {
    for (int i = 0; i < n; ++i) tick(in, fixated_x);
  }
  // One tick in which reaching reports the arm at `target`.
  Actions arrive(const Position& target) {
    Perception p;
    p.reaching = ReachingStatus{false, true, target, t + 0.01};
    return tick(p);
  }
  // The command heard with the scene in view.
  Actions hear(const std::string& command) {
    Perception heard;
    heard.objects = scene();
    heard.heard = command;
    return tick(heard);
  }
  // The object at `fixated_x` held in the fovea for 0.6 s (what attending needs).
  void fixate(double fixated_x) { ticks(60, {}, fixated_x); }
  // Goal selection's answer to the `seq`-th command.
  Actions decide(Goal goal, int seq) {
    Perception decided;
    decided.goal = GoalDecision{goal, seq};
    return tick(decided);
  }
};

std::vector<std::string> names(const TaskSequence& s) {
  std::vector<std::string> out;
  for (const auto& p : s.phases()) out.push_back(p.name);
  return out;
}

}  // namespace

TEST(TaskSequence, DoesNothingWithoutACommandEvenWithObjectsInView) {
  Rig rig;
  Perception in;
  in.objects = scene();
  in.gaze = Gaze{true, 0, 0};
  in.goal = GoalDecision{Goal::Drop, 0};
  in.reaching = ReachingStatus{false, true, {0, 0, 0}, 0.005};
  in.grasping = GraspingStatus{0, true, false, 0.005};
  rig.ticks(500, in);
  EXPECT_EQ(rig.sequence.phase(), Phase::Waiting);
  EXPECT_TRUE(rig.sequence.phases().empty());
  for (const Actions& a : rig.actions) {
    EXPECT_FALSE(a.attend);
    EXPECT_FALSE(a.reach_target);
    EXPECT_FALSE(a.grasp);
  }
  // A word that is none of the 28 commands is not a command either.
  in.heard = "open the window";
  rig.tick(in);
  EXPECT_EQ(rig.sequence.phase(), Phase::Waiting);
}

TEST(TaskSequence, DropRunsEveryPhaseInOrderAndTargetsTheCubeThenAboveTheBasket) {
  Rig rig;
  const Actions first = rig.hear("drop blue cube into basket");
  ASSERT_TRUE(first.attend);
  EXPECT_EQ(first.attend->rfind("blue 0.55", 0), 0u) << *first.attend;  // the cube, not the ball
  rig.fixate(0.55);                                                     // fixated for 0.6 s
  ASSERT_EQ(rig.sequence.phase(), Phase::SelectGoal);
  const Actions reach = rig.decide(Goal::Drop, 1);
  ASSERT_TRUE(reach.reach_target);
  EXPECT_NEAR((*reach.reach_target)[0], 0.27, 1e-9);
  EXPECT_NEAR((*reach.reach_target)[1], -0.08, 1e-9);

  const Actions grasp = rig.arrive(*reach.reach_target);
  ASSERT_TRUE(grasp.grasp);
  EXPECT_EQ(*grasp.grasp, "grasp");
  Perception closed;
  closed.grasping = GraspingStatus{2, true, true, rig.t + 0.01};
  const Actions lift = rig.tick(closed);
  ASSERT_TRUE(lift.reach_target);
  EXPECT_NEAR((*lift.reach_target)[2], -0.04 + 0.10, 1e-9);
  rig.arrive(*lift.reach_target);
  Actions look;  // the object is checked to have left the table first
  for (int i = 0; i < 60 && !look.attend; ++i) look = rig.tick({});
  ASSERT_TRUE(look.attend);
  EXPECT_EQ(*look.attend, "magenta");
  Actions above = look;  // the basket was seen often enough on the way: no search
  for (int i = 0; i < 80 && !above.reach_target; ++i) above = rig.tick({}, 0.75);
  ASSERT_TRUE(above.reach_target);
  EXPECT_NEAR((*above.reach_target)[1], -0.27, 1e-9);
  EXPECT_NEAR((*above.reach_target)[2], -0.05 + 0.15, 1e-9);
  const Actions release = rig.arrive(*above.reach_target);
  ASSERT_TRUE(release.grasp);
  EXPECT_EQ(*release.grasp, "release");
  Perception open;
  open.grasping = GraspingStatus{0, true, false, rig.t + 0.01};
  const Actions home = rig.tick(open);
  ASSERT_TRUE(home.reach_target);
  EXPECT_EQ(*home.reach_target, (Position{0, 0, 0}));
  rig.arrive({0, 0, 0});
  EXPECT_EQ(rig.sequence.phase(), Phase::Done);
  EXPECT_EQ(names(rig.sequence),
            (std::vector<std::string>{"attend", "select_goal", "reach", "grasp", "lift",
                                      "find_basket", "reach_basket", "release", "home", "done"}));
}

TEST(TaskSequence, IdleGoalKeepsLookingAndAStalledPhaseFailsAndLetsGo) {
  Rig rig;
  rig.hear("blue ball");
  rig.fixate(0.40);
  const Actions a = rig.decide(Goal::Idle, 1);
  EXPECT_FALSE(a.reach_target);
  EXPECT_EQ(rig.sequence.phase(), Phase::Fixate);
  EXPECT_TRUE(rig.sequence.complete());

  // "grasp blue cube": the hand closes but never reports done.
  Perception grasp;
  grasp.heard = "grasp blue cube";
  rig.tick(grasp);
  rig.fixate(0.55);
  const Actions reach = rig.decide(Goal::Grasp, 2);
  ASSERT_TRUE(reach.reach_target);
  Perception there;
  there.reaching = ReachingStatus{false, true, *reach.reach_target, rig.t + 0.01};
  rig.tick(there);
  ASSERT_EQ(rig.sequence.phase(), Phase::Grasp);
  bool released = false;
  for (int i = 0; i < 1700; ++i)
    released |= rig.tick({}).grasp == std::optional<std::string>("release");
  EXPECT_EQ(rig.sequence.phase(), Phase::Failed);
  EXPECT_TRUE(released);
  EXPECT_NE(rig.sequence.failure().find("grasp"), std::string::npos) << rig.sequence.failure();
}

TEST(TaskSequence, AReachTargetBelowTheTableIsRaisedToTheLowestObjectCentre) {
  for (const double table_top : {-0.06, -0.09}) {
    SequencerSettings settings;
    settings.table_top = table_top;  // the cube is seen at z -0.04
    Rig rig;
    rig.sequence = TaskSequence{settings};
    rig.hear("grasp blue cube");
    rig.fixate(0.55);
    ASSERT_EQ(rig.sequence.phase(), Phase::SelectGoal);
    const Actions reach = rig.decide(Goal::Grasp, 1);
    ASSERT_TRUE(reach.reach_target);
    EXPECT_NEAR((*reach.reach_target)[2], std::max(-0.04, table_top + 0.02), 1e-9);
    EXPECT_NEAR((*reach.reach_target)[0], 0.27, 1e-9);
  }
}

TEST(TaskSequence, ABasketSeenHighAboveTheTableIsTheHandInFrontOfItAndIsIgnored) {
  SequencerSettings settings;
  settings.table_top = -0.06;
  settings.basket_sightings = 0;  // always look for it: the sightings while it is hidden count
  Rig rig;
  rig.sequence = TaskSequence{settings};
  rig.hear(
      "drop blue cube into basket");  // the basket seen on the table while the cube is attended
  rig.fixate(0.55);
  const Actions reach = rig.decide(Goal::Drop, 1);
  Perception p;
  p.reaching = ReachingStatus{false, true, *reach.reach_target, rig.t + 0.01};
  rig.tick(p);
  Perception closed;
  closed.grasping = GraspingStatus{2, true, true, rig.t + 0.01};
  const Actions lift = rig.tick(closed);
  p.reaching = ReachingStatus{false, true, *lift.reach_target, rig.t + 0.01};
  rig.tick(p);
  rig.ticks(60, {});
  ASSERT_EQ(rig.sequence.phase(), Phase::FindBasket);
  auto occluded = scene();
  occluded[2].root = {0.26, -0.08, 0.21};  // the lifted hand's depth where the basket is
  occluded[2].image_x = 0.5;
  occluded[1].root = {0.27, -0.08, 0.06};  // the cube is up in the hand
  Actions above;
  int ticks = 0;
  for (; ticks < 600 && !above.reach_target; ++ticks) {
    Perception seen;
    seen.objects = occluded;
    seen.gaze = Gaze{true, 0, 0};
    above = rig.tick(seen);
  }
  ASSERT_TRUE(above.reach_target);
  EXPECT_GE(ticks, 390);  // not the fixation: the basket_search time, then where it was seen
  EXPECT_NEAR((*above.reach_target)[0], 0.30, 1e-9);
  EXPECT_NEAR((*above.reach_target)[1], -0.27, 1e-9);
}

TEST(TaskSequence, ANamedObjectOutOfViewIsSearchedForThenAttendedOrGivenUpOn) {
  Rig rig;
  Perception in;
  in.heard = "reach blue cube";
  in.objects = std::vector<SeenObject>{scene()[2]};  // the basket only: the cube is out of view
  in.gaze = Gaze{false, 0, 0};
  rig.tick(in);
  in.heard.reset();
  rig.ticks(40, in);  // 0.4 s: not yet searching
  for (const Actions& a : rig.actions) EXPECT_FALSE(a.attend && a.attend->starts_with("look"));
  rig.ticks(20, in);
  const auto looks = [&] {
    std::vector<std::string> out;
    for (const Actions& a : rig.actions)
      if (a.attend && a.attend->starts_with("look ")) out.push_back(*a.attend);
    return out;
  };
  ASSERT_EQ(looks().size(), 1u);
  EXPECT_EQ(looks()[0], "look -38.0 0.0 -18.0 -34.0 0.0 0.0");
  rig.ticks(100, in);  // a second posture after search_hold_s
  ASSERT_EQ(looks().size(), 2u);
  EXPECT_NE(looks()[0], looks()[1]);
  EXPECT_EQ(rig.sequence.search_steps(), 2);
  // Seen from there: the gaze is sent to the cube, and the search stops.
  in.objects = scene();
  rig.actions.clear();
  rig.ticks(150, in);
  EXPECT_TRUE(looks().empty());
  bool attended_cube = false;
  for (const Actions& a : rig.actions)
    attended_cube |= a.attend && a.attend->starts_with("blue 0.55");
  EXPECT_TRUE(attended_cube);
  EXPECT_EQ(rig.sequence.phase(), Phase::Attend);
  // Never seen again: the phase timeout ends the search with a clear failure.
  in.objects = std::vector<SeenObject>{scene()[2]};
  rig.ticks(1600, in);
  EXPECT_EQ(rig.sequence.phase(), Phase::Failed);
  EXPECT_NE(rig.sequence.failure().find("search postures"), std::string::npos);
}

TEST(TaskSequence, AGraspLostAsItIsLiftedIsTriedAgainFromTheStartThenGivenUp) {
  SequencerSettings settings;
  settings.grasp_attempts = 2;
  settings.table_top = -0.06;
  Rig rig{TaskSequence{settings}, 0, {}};
  rig.hear("drop blue cube into basket");
  const auto grasp_and_lose_it = [&] {
    rig.fixate(0.55);
    const Actions reach = rig.decide(Goal::Drop, 1);
    EXPECT_TRUE(reach.reach_target);
    if (!reach.reach_target) return;
    rig.arrive(*reach.reach_target);
    Perception closed;
    closed.grasping = GraspingStatus{2, true, true, rig.t + 0.01};
    const Actions lift = rig.tick(closed);
    EXPECT_TRUE(lift.reach_target);
    if (!lift.reach_target) return;
    rig.arrive(*lift.reach_target);
    Perception left;  // the hand is up, the cube still on the table where it was
    left.objects = scene();
    rig.ticks(60, left);
  };
  grasp_and_lose_it();
  EXPECT_EQ(rig.sequence.phase(), Phase::Release);
  EXPECT_EQ(rig.sequence.attempt(), 2);
  EXPECT_NE(rig.sequence.retry_reason().find("stayed on the table"), std::string::npos);
  Perception open;
  open.grasping = GraspingStatus{0, true, false, rig.t + 0.01};
  rig.tick(open);
  ASSERT_EQ(rig.sequence.phase(), Phase::Home);
  rig.arrive({0, 0, 0});
  EXPECT_EQ(rig.sequence.phase(), Phase::Attend);  // the same command again
  grasp_and_lose_it();
  EXPECT_EQ(rig.sequence.phase(), Phase::Failed);
  EXPECT_NE(rig.sequence.failure().find("attempt 2 of 2"), std::string::npos)
      << rig.sequence.failure();
  const auto n = names(rig.sequence);
  EXPECT_EQ(std::count(n.begin(), n.end(), "retry"), 1);
  EXPECT_EQ(std::count(n.begin(), n.end(), "attend"), 2);
}

TEST(TaskSequence, AnObjectPushedAwayIsTriedAgainWhereItLiesButAnotherOfItsColourIsNotIt) {
  SequencerSettings settings;
  settings.table_top = -0.06;
  const auto lift_then_see = [&](double roundness) {
    Rig rig{TaskSequence{settings}, 0, {}};
    rig.hear("drop blue cube into basket");
    rig.fixate(0.55);
    const Actions reach = rig.decide(Goal::Drop, 1);
    EXPECT_TRUE(reach.reach_target);
    if (!reach.reach_target) return rig.sequence.phase();
    rig.arrive(*reach.reach_target);
    Perception closed;
    closed.grasping = GraspingStatus{2, true, true, rig.t + 0.01};
    const Actions lift = rig.tick(closed);
    EXPECT_TRUE(lift.reach_target);
    if (!lift.reach_target) return rig.sequence.phase();
    rig.arrive(*lift.reach_target);
    // The hand is up; on the table lies one blue object, 20 cm from where the cube was taken
    // (further than left_behind), of the given roundness.
    SeenObject seen = scene()[1];
    seen.root = {0.27, -0.28, -0.04};
    seen.roundness = roundness;
    Perception after;
    after.objects = std::vector<SeenObject>{seen};
    rig.ticks(60, after);
    return rig.sequence.phase();
  };
  EXPECT_EQ(lift_then_see(0.78), Phase::Release);  // as square as only a cube is: pushed
  // The blue ball: the cube is in the hand, carried to the basket seen before the command.
  EXPECT_EQ(lift_then_see(0.95), Phase::ReachBasket);
}

// A held ball slips out of a hand kept still: once the basket has been seen on the table often
// enough, the hand goes to it as soon as the lift is checked, without a fixation; with fewer
// sightings it looks for the basket first.
TEST(TaskSequence, AHeldObjectIsCarriedToTheRememberedBasketWithoutWaiting) {
  for (const int seen_before : {25, 5}) {
    SequencerSettings settings;
    settings.table_top = -0.06;
    Rig rig;
    rig.sequence = TaskSequence{settings};
    Perception home_view;
    home_view.objects = scene();
    rig.ticks(seen_before, home_view);  // the home gaze, before any command
    Perception heard;
    heard.heard = "drop blue cube into basket";
    rig.tick(heard);
    auto cube_only = scene();
    cube_only.pop_back();  // from here on the basket is out of view
    for (int i = 0; i < 60; ++i) {
      Perception fixating;
      fixating.objects = cube_only;
      fixating.gaze = Gaze{true, 0, 0};
      for (auto& o : *fixating.objects) o.image_x += 0.5 - 0.55;
      rig.tick(fixating);
    }
    ASSERT_EQ(rig.sequence.phase(), Phase::SelectGoal);
    const Actions reach = rig.decide(Goal::Drop, 1);
    rig.arrive(*reach.reach_target);
    Perception closed;
    closed.grasping = GraspingStatus{2, true, true, rig.t + 0.01};
    const Actions lift = rig.tick(closed);
    rig.arrive(*lift.reach_target);
    Actions above;
    int ticks = 0;
    for (; ticks < 600 && !above.reach_target; ++ticks) above = rig.tick({});
    ASSERT_TRUE(above.reach_target) << seen_before;
    EXPECT_EQ(rig.sequence.phase(), Phase::ReachBasket);
    if (seen_before >= settings.basket_sightings) {
      EXPECT_LE(ticks, 60);  // the lift check (0.5 s), then at once
    } else {
      EXPECT_GE(ticks, 440);  // the lift check and the whole basket search (4 s)
    }
    EXPECT_NEAR((*above.reach_target)[0], 0.30, 1e-9);
    EXPECT_NEAR((*above.reach_target)[1], -0.27, 1e-9);
    EXPECT_NEAR((*above.reach_target)[2], -0.06 + 0.15, 1e-9);
  }
}

// The learnt reach lands the hand point a few mm high near the robot, and a ball closed on above
// its equator is squeezed out: a ball is aimed ball_offset lower than it is seen, a cube is not.
TEST(TaskSequence, ABallIsReachedBallOffsetBelowWhereItIsSeenACubeWhereItIs) {
  const auto reach_for = [](const std::string& command, double fixated_x) {
    SequencerSettings settings;
    settings.ball_offset = {0.001, 0.002, -0.006};
    Rig rig;
    rig.sequence = TaskSequence{settings};
    rig.hear(command);
    rig.fixate(fixated_x);
    return rig.decide(Goal::Drop, 1).reach_target.value_or(Position{});
  };
  const Position ball = reach_for("drop blue ball into basket", 0.40);
  EXPECT_NEAR(ball[0], 0.34 + 0.001, 1e-9);
  EXPECT_NEAR(ball[1], 0.02 + 0.002, 1e-9);
  EXPECT_NEAR(ball[2], -0.03 - 0.006, 1e-9);
  const Position cube = reach_for("drop blue cube into basket", 0.55);
  EXPECT_EQ(cube, (Position{0.27, -0.08, -0.04}));
}
