// ODE's error path (ode_error.hpp): what ODE would abort the process on
// reaches the project as an exception, and its messages are counted.
#include "lauv/model/ode_error.hpp"

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <string>

#include "lauv/model/world.hpp"
#include "lauv_params.hpp"

namespace lauv::model {
namespace {

// A world made first: it installs the handlers and initialises ODE.
class OdeErrorTest : public ::testing::Test {
 protected:
  World world{WorldConfig{}};
};

TEST_F(OdeErrorTest, DebianLibodesOwnAssertionOnAZeroMassThrowsInsteadOfAborting) {
  // dBodySetMass checks the mass with dUASSERT (dMassCheck): under ODE's own
  // debug handler this is SIGABRT.
  dWorldID w = dWorldCreate();
  dBodyID b = dBodyCreate(w);
  dMass m;
  dMassSetZero(&m);
  try {
    dBodySetMass(b, &m);
    FAIL() << "libode accepted a zero mass";
  } catch (const OdeError& e) {
    EXPECT_NE(std::string(e.what()).find("ODE assertion"), std::string::npos) << e.what();
  }
  dBodyDestroy(b);
  dWorldDestroy(w);
}

TEST_F(OdeErrorTest, AnOdeErrorThrowsWithItsNumberAndMessage) {
  try {
    dError(7, "bad thing %d", 42);
    FAIL() << "dError returned";
  } catch (const OdeError& e) {
    EXPECT_EQ(e.number(), 7);
    EXPECT_STREQ(e.what(), "ODE error 7: bad thing 42");
  }
}

TEST_F(OdeErrorTest, AMessageIsCountedAndKeptNotPrinted) {
  const std::uint64_t before = ode_message_count();
  dMessage(3, "LCP internal error, s <= 0 (s=%.4e)", -1.0);
  EXPECT_EQ(ode_message_count(), before + 1);
  EXPECT_STREQ(last_ode_message(), "ODE message 3: LCP internal error, s <= 0 (s=-1.0000e+00)");
}

TEST_F(OdeErrorTest, AWorldStillStepsItsVehicleWithTheHandlersInstalled) {
  const VehicleId id = world.add_vehicle("lauv", testing::lauv_params(), VehicleState{});
  for (int i = 0; i < 10; ++i)
    world.step();
  EXPECT_FALSE(world.failed());
  EXPECT_EQ(world.tick(), 10);
  EXPECT_TRUE(world.ode_error().empty());
  EXPECT_EQ(world.ode_message_count(), 0u);
  EXPECT_TRUE(world.state(id).nu.allFinite());
}

}  // namespace
}  // namespace lauv::model
