// The run loop (run/run_loop.hpp) with recording observers on a free grain: the calls come
// in the order the observers were added (begin, then after each firing step, then end once),
// a stop request ends the run after the step it was made at, a signal ends it as Interrupted
// after the step it arrived in (not after the last one), and a failing step ends every
// observer with Failed before the error propagates.
#include <gtest/gtest.h>

#include <csignal>
#include <string>
#include <vector>

#include "run/interrupt.hpp"
#include "run/run_loop.hpp"
#include "support/analytic_shapes.hpp"

namespace rdem {
namespace {

struct Recorder final : Observer {
  Recorder(std::string name, Trigger t, std::vector<std::string>& log)
      : Observer(std::move(t)), name(std::move(name)), log(log) {}
  void begin(const Simulation& sim, RunControl&) override {
    log.push_back(name + " begin " + std::to_string(sim.stepCount()));
  }
  void observe(const Simulation& sim, RunControl&) override {
    log.push_back(name + " " + std::to_string(sim.stepCount()));
  }
  void end(const Simulation& sim, RunEnd how, RunControl&) override {
    log.push_back(name + " end " + std::to_string(sim.stepCount()) +
                  (how == RunEnd::Completed     ? " completed"
                   : how == RunEnd::Interrupted ? " interrupted"
                                                : " failed"));
  }
  std::string name;
  std::vector<std::string>& log;
};

struct StopAt final : Observer {
  explicit StopAt(long step) : Observer(Trigger::atStep(step)) {}
  void observe(const Simulation&, RunControl& run) override { run.requestStop("enough"); }
};

struct RaiseAt final : Observer {
  explicit RaiseAt(long step) : Observer(Trigger::atStep(step)) {}
  void observe(const Simulation&, RunControl&) override { std::raise(SIGTERM); }
};

void freeGrain(Simulation& sim) {
  sim.addShape(support::analyticSphere(0.5));
  sim.addGrain(0, Vec3::Zero(), Quat::Identity(), Vec3(1, 0, 0));
  sim.setTimeStep(1e-3);
  sim.initialize();
}

TEST(RunLoop, CallsObserversInOrderAndEndsAtTheLastStep) {
  Simulation sim;
  freeGrain(sim);
  std::vector<std::string> log;
  RunLoop loop(sim, 4);
  loop.add<Recorder>("a", Trigger::everySteps(2), log);
  loop.add<Recorder>("b", Trigger::atStep(3), log);
  const RunOutcome outcome = loop.run();
  EXPECT_EQ(outcome.end, RunEnd::Completed);
  EXPECT_EQ(outcome.steps, 4);
  EXPECT_TRUE(outcome.stopReason.empty());
  EXPECT_EQ(log, (std::vector<std::string>{"a begin 0", "b begin 0", "a 2", "b 3", "a 4", "a end 4 completed",
                                           "b end 4 completed"}));
}

TEST(RunLoop, AStopRequestEndsTheRunAfterItsStep) {
  Simulation sim;
  freeGrain(sim);
  std::vector<std::string> log;
  RunLoop loop(sim, 100);
  loop.add<StopAt>(3);
  loop.add<Recorder>("a", Trigger(), log);
  const RunOutcome outcome = loop.run();
  EXPECT_EQ(outcome.end, RunEnd::Completed);
  EXPECT_EQ(outcome.stopReason, "enough");
  EXPECT_EQ(sim.stepCount(), 3);
  EXPECT_EQ(log.back(), "a end 3 completed");
}

TEST(RunLoop, ASignalEndsTheRunAsInterruptedAfterItsStep) {
  Simulation sim;
  freeGrain(sim);
  std::vector<std::string> log;
  installInterruptHandlers();
  RunLoop loop(sim, 100);
  loop.add<RaiseAt>(5);
  loop.add<Recorder>("a", Trigger(), log);
  const RunOutcome outcome = loop.run();
  EXPECT_EQ(outcome.end, RunEnd::Interrupted);
  EXPECT_EQ(outcome.signal, SIGTERM);
  EXPECT_EQ(sim.stepCount(), 5);
  EXPECT_EQ(log.back(), "a end 5 interrupted");
  installInterruptHandlers();  // forget the signal
}

TEST(RunLoop, ASignalAtTheLastStepDoesNotInterrupt) {
  Simulation sim;
  freeGrain(sim);
  std::vector<std::string> log;
  installInterruptHandlers();
  RunLoop loop(sim, 5);
  loop.add<RaiseAt>(5);
  loop.add<Recorder>("a", Trigger(), log);
  EXPECT_EQ(loop.run().end, RunEnd::Completed);
  EXPECT_EQ(log.back(), "a end 5 completed");
  installInterruptHandlers();
}

TEST(RunLoop, AFailingStepEndsEveryObserverThenPropagates) {
  // Two spheres 0.01 apart closing at 400: in one step of 1e-3 they overlap by 0.39, more
  // than the admissible half of R = 0.5.
  Simulation sim;
  sim.addShape(support::analyticSphere(0.5));
  sim.addGrain(0, Vec3(-0.505, 0, 0), Quat::Identity(), Vec3(200, 0, 0));
  sim.addGrain(0, Vec3(0.505, 0, 0), Quat::Identity(), Vec3(-200, 0, 0));
  sim.setTimeStep(1e-3);
  sim.initialize();
  std::vector<std::string> log;
  RunLoop loop(sim, 10);
  loop.add<Recorder>("a", Trigger(), log);
  EXPECT_THROW(loop.run(), SimulationError);
  EXPECT_EQ(log.back(), "a end 1 failed");
}

}  // namespace
}  // namespace rdem
