#pragma once
// A single calm-water world driven through a trial by the batch kernel itself (one lane of a
// block), so the trials validate exactly the code that training runs.

#include "dynamics/lane_block.hpp"

#include "usv/dynamics.hpp"
#include "usv/state.hpp"

namespace usv::detail {

class TrialWorld {
 public:
  TrialWorld(const Model& model, double speed, double push, double turn)
      : model_(model), state_(make_state(1, 0)) {
    WorldStart start;
    start.u = static_cast<Real>(speed);
    start.push = static_cast<Real>(push);
    start.turn = static_cast<Real>(turn);
    reset_world(model_, state_, 0, start);
    load_block(model_, state_, 0, 1, block_);
  }
  void command(double push, double turn) {
    apply_action(state_, 0, static_cast<Real>(push), static_cast<Real>(turn));
    block_.push[0] = state_.command_push[0];
    block_.turn[0] = state_.command_turn[0];
  }
  void substep() { substep_block(model_, block_); }
  double x() const { return block_.x[0]; }
  double y() const { return block_.y[0]; }
  double psi() const { return block_.psi[0]; }
  double u() const { return block_.u[0]; }
  double v() const { return block_.v[0]; }
  double dt() const { return model_.dt; }

 private:
  const Model& model_;
  State state_;
  LaneBlock block_;
};

}  // namespace usv::detail
