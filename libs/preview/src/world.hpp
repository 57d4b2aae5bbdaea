// The thin layer over Box2D: a flat pitch with round players and a rolling ball.
// Units are metres, seconds and metres per second; one step() is one cycle of the
// profile. Nothing outside world.cpp sees a Box2D type.
#pragma once

#include <memory>
#include <vector>

#include "setplay/core/vocabulary.hpp"

class b2World;
class b2Body;
struct b2Vec2;

namespace setplay::preview {

struct WorldConfig {
  double cycle_seconds = 0.1;   // one step()
  int substeps = 1;             // Box2D steps per cycle
  double scale = 1.0;           // Box2D units per metre
  double player_radius = 0.3;
  double ball_radius = 0.085;
  double ball_decay = 0.94;     // speed factor per cycle, matched by linear damping
  double boundary_half_length = 55;  // players are kept inside this box (a chain loop)
  double boundary_half_width = 37;
};

WorldConfig world_config_for(const FieldProfile& profile);

class World {
 public:
  explicit World(const WorldConfig& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  int add_player(Vec2 position);  // returns the player's index, counting from 0
  int player_count() const { return static_cast<int>(players_.size()); }

  void set_player_velocity(int player, Vec2 velocity);
  Vec2 player_position(int player) const;
  Vec2 player_velocity(int player) const;
  void place_player(int player, Vec2 position);

  void set_ball(Vec2 position, Vec2 velocity);
  void set_ball_velocity(Vec2 velocity);
  Vec2 ball_position() const;
  Vec2 ball_velocity() const;

  void step();  // advance one cycle
  const WorldConfig& config() const { return config_; }

 private:
  b2Vec2 to_b2(Vec2 v) const;  // metres -> Box2D units
  Vec2 from_b2(const b2Vec2& v) const;

  WorldConfig config_;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> players_;  // owned by world_
  b2Body* ball_ = nullptr;
};

}  // namespace setplay::preview
