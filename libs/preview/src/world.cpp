#include "world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

namespace setplay::preview {
namespace {

// Collision categories: players bump into each other and into the boundary; the ball
// touches nothing (control of the ball is the skills' business, not contact physics).
constexpr uint16 kPlayerCategory = 0x0001;
constexpr uint16 kBoundaryCategory = 0x0002;
constexpr uint16 kBallCategory = 0x0004;

}  // namespace
}  // namespace setplay::preview

// ---- Box2D's profiling clock, switched off.
// Box2D 2.4 times every Step, and every island inside it, with b2Timer (gettimeofday, some
// thirty reads a Step) only to fill b2World::GetProfile, which nothing here reads. On a VM
// whose clock is kvm-clock those reads cost a third of a trial of `setplay eval`
// (docs/eval.md, "Speed"), and Debian's libbox2d has no switch for them. The library calls
// the timer through its PLT, so these definitions, linked into every program that has a
// World (this file), take the place of the library's: the profile reads 0 ms, the physics
// is the same (world_test checks both).
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }

namespace setplay::preview {

b2Vec2 World::to_b2(Vec2 v) const {
  return b2Vec2(static_cast<float>(v.x * config_.scale), static_cast<float>(v.y * config_.scale));
}
Vec2 World::from_b2(const b2Vec2& v) const { return Vec2{v.x / config_.scale, v.y / config_.scale}; }

WorldConfig world_config_for(const FieldProfile& profile) {
  WorldConfig config;
  config.cycle_seconds = profile.cycle_seconds;
  // Keep the fastest body under 3/4 of Box2D's per-step travel limit by substeps.
  // (Shrinking the world instead would save steps, but then a player moves further
  // than two radii per step and runs through other players: Box2D has no continuous
  // collision between moving bodies unless they are bullets.)
  const double per_cycle = std::max(profile.ball_speed_max, profile.player_speed_max) * profile.cycle_seconds;
  config.scale = 1.0;
  config.substeps = std::max(1, static_cast<int>(std::ceil(per_cycle / (0.75 * b2_maxTranslation))));
  config.player_radius = profile.player_radius;
  config.ball_radius = profile.ball_radius;
  config.ball_decay = profile.ball_decay;
  // Corner and throw-in takers stand on or just beyond the lines: leave them room.
  const double margin = std::max(2.0, 0.05 * profile.length);
  config.boundary_half_length = profile.length / 2 + margin;
  config.boundary_half_width = profile.width / 2 + margin;
  return config;
}

World::World(const WorldConfig& config) : config_(config), world_(std::make_unique<b2World>(b2Vec2(0, 0))) {
  // The boundary: a chain loop. Chains collide on their right side only, so the loop is
  // wound clockwise to face inwards.
  b2BodyDef boundary_def;
  b2Body* boundary = world_->CreateBody(&boundary_def);
  const float hl = static_cast<float>(config_.boundary_half_length * config_.scale);
  const float hw = static_cast<float>(config_.boundary_half_width * config_.scale);
  const b2Vec2 corners[4] = {b2Vec2(-hl, -hw), b2Vec2(-hl, hw), b2Vec2(hl, hw), b2Vec2(hl, -hw)};
  b2ChainShape chain;
  chain.CreateLoop(corners, 4);
  b2FixtureDef boundary_fixture;
  boundary_fixture.shape = &chain;
  boundary_fixture.filter.categoryBits = kBoundaryCategory;
  boundary_fixture.filter.maskBits = kPlayerCategory;
  boundary->CreateFixture(&boundary_fixture);

  b2BodyDef ball_def;
  ball_def.type = b2_dynamicBody;
  ball_def.bullet = false;
  ball_def.fixedRotation = true;
  // Box2D damps v by 1/(1 + h c) per step; n steps of h per cycle must give `decay`.
  const double h = config_.cycle_seconds / config_.substeps;
  const double per_step = std::pow(config_.ball_decay, 1.0 / config_.substeps);
  ball_def.linearDamping = static_cast<float>((1.0 / per_step - 1.0) / h);
  ball_ = world_->CreateBody(&ball_def);
  b2CircleShape ball_shape;
  ball_shape.m_radius = static_cast<float>(config_.ball_radius * config_.scale);
  b2FixtureDef ball_fixture;
  ball_fixture.shape = &ball_shape;
  ball_fixture.density = 1.0f;
  ball_fixture.filter.categoryBits = kBallCategory;
  ball_fixture.filter.maskBits = 0;
  ball_->CreateFixture(&ball_fixture);
}

World::~World() = default;

int World::add_player(Vec2 position) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.fixedRotation = true;
  def.position = to_b2(position);
  b2Body* body = world_->CreateBody(&def);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(config_.player_radius * config_.scale);
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = 1.0f;
  fixture.friction = 0.0f;
  fixture.restitution = 0.0f;
  fixture.filter.categoryBits = kPlayerCategory;
  fixture.filter.maskBits = kPlayerCategory | kBoundaryCategory;
  body->CreateFixture(&fixture);
  players_.push_back(body);
  return static_cast<int>(players_.size()) - 1;
}

void World::set_player_velocity(int player, Vec2 velocity) {
  players_[player]->SetLinearVelocity(to_b2(velocity));
}
Vec2 World::player_position(int player) const { return from_b2(players_[player]->GetPosition()); }
Vec2 World::player_velocity(int player) const { return from_b2(players_[player]->GetLinearVelocity()); }
void World::place_player(int player, Vec2 position) {
  players_[player]->SetTransform(to_b2(position), 0.0f);
}

void World::set_ball(Vec2 position, Vec2 velocity) {
  ball_->SetTransform(to_b2(position), 0.0f);
  ball_->SetLinearVelocity(to_b2(velocity));
}
void World::set_ball_velocity(Vec2 velocity) { ball_->SetLinearVelocity(to_b2(velocity)); }
Vec2 World::ball_position() const { return from_b2(ball_->GetPosition()); }
Vec2 World::ball_velocity() const { return from_b2(ball_->GetLinearVelocity()); }

void World::step() {
  const float h = static_cast<float>(config_.cycle_seconds / config_.substeps);
  for (int i = 0; i < config_.substeps; ++i) world_->Step(h, 4, 2);
}

}  // namespace setplay::preview
