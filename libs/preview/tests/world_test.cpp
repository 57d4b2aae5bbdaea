// The Box2D layer: ball decay per cycle, players that collide instead of passing
// through each other, and a boundary that holds.
#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include <vector>

#include "geometry.hpp"
#include "world.hpp"

namespace setplay::preview {
namespace {

TEST(World, BallSlowsByTheProfilesDecayEachCycle) {
  for (const FieldProfile& profile : field_profiles()) {
    World world(world_config_for(profile));
    world.set_ball({0, 0}, {profile.ball_speed_max, 0});
    world.step();
    EXPECT_NEAR(world.ball_velocity().x, profile.ball_speed_max * profile.ball_decay, 1e-3) << profile.name;
    world.step();
    EXPECT_NEAR(world.ball_velocity().x, profile.ball_speed_max * profile.ball_decay * profile.ball_decay, 1e-3);
  }
}

TEST(World, PlayersBumpIntoEachOtherAtFullSpeed) {
  const FieldProfile& profile = default_profile();
  World world(world_config_for(profile));
  const int runner = world.add_player({-3, 0});
  const int stander = world.add_player({0, 0});
  for (int i = 0; i < 10; ++i) {
    world.set_player_velocity(runner, {profile.player_speed_max, 0});
    world.set_player_velocity(stander, {0, 0});
    world.step();
  }
  EXPECT_LT(world.player_position(runner).x, world.player_position(stander).x);
}

TEST(World, TheBoundaryKeepsPlayersNearTheField) {
  const FieldProfile& profile = default_profile();
  const WorldConfig config = world_config_for(profile);
  World world(config);
  const int player = world.add_player({50, 30});
  for (int i = 0; i < 100; ++i) {
    world.set_player_velocity(player, {profile.player_speed_max, profile.player_speed_max});
    world.step();
  }
  EXPECT_LE(world.player_position(player).x, config.boundary_half_length);
  EXPECT_LE(world.player_position(player).y, config.boundary_half_width);
  EXPECT_GT(world.player_position(player).x, profile.length / 2);  // it did get past the line
}

TEST(World, NoBodyOutrunsBox2dsStepLimit) {
  for (const FieldProfile& profile : field_profiles()) {
    const WorldConfig config = world_config_for(profile);
    const double per_step = profile.ball_speed_max * profile.cycle_seconds / config.substeps;
    EXPECT_LT(per_step, 2.0) << profile.name;  // b2_maxTranslation
    World world(config);
    world.set_ball({0, 0}, {profile.ball_speed_max, 0});
    world.step();
    EXPECT_NEAR(world.ball_position().x, profile.ball_speed_max * profile.cycle_seconds * profile.ball_decay, 0.05 * profile.ball_speed_max * profile.cycle_seconds);
  }
}

// world.cpp replaces Box2D's profiling clock (it read the time some thirty times a Step):
// libbox2d's own Step must see that clock, so its profile reads 0 ms even for a Step that
// takes a good while, and the bodies still move.
TEST(World, Box2dsStepNoLongerReadsTheClock) {
  World linked(world_config_for(default_profile()));  // this test links world.cpp's timer
  b2World world(b2Vec2(0, 0));
  std::vector<b2Body*> bodies;
  for (int i = 0; i < 400; ++i) {  // a heap of overlapping discs: a slow Step
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(static_cast<float>(i % 20) * 0.1f, static_cast<float>(i / 20) * 0.1f);
    b2Body* body = world.CreateBody(&def);
    b2CircleShape shape;
    shape.m_radius = 0.3f;
    body->CreateFixture(&shape, 1.0f);
    bodies.push_back(body);
  }
  const b2Vec2 before = bodies.front()->GetPosition();
  float profiled = 0;
  for (int k = 0; k < 20; ++k) {
    world.Step(0.1f, 8, 3);
    profiled += world.GetProfile().step + world.GetProfile().solve + world.GetProfile().collide;
  }
  EXPECT_EQ(profiled, 0.0f);
  EXPECT_GT(b2Distance(before, bodies.front()->GetPosition()), 0.01f);  // the heap spread
}

}  // namespace
}  // namespace setplay::preview
