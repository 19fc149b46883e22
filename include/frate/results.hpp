#pragma once
// What a run leaves in memory: the stored time history (print schedule of
// Table 3-2), the initial deflections, the separations and the DEBUG blocks.
// Observers (listing, CSV, JSON, plots) read only this and the Model.
//
// Stored frames are contiguous row-major blocks (frames × columns), one block per
// quantity, so that NumPy or Eigen can view them without a copy.

#include <cstddef>
#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace frate {

/// One instant, viewed in the memory of whoever holds it. Arrays use the model's
/// index tables (model.hpp).
struct FrameView {
  double t = 0.0;                  // s
  std::span<const double> y;       // state, Appendix B order: (vel, disp) per DOF
  std::span<const double> ydot;    // derivative of y at this instant
  std::span<const double> force;   // F(1..n_springs), then the lading forces (3 per lading), ...
  std::span<const double> zi;      // ZI(1..6) rail inputs, in
  std::span<const double> zid;     // d/dt ZI(1..6), in/s
};

/// Stored frames: one row per instant in each block.
class FrameBlock {
 public:
  static constexpr int n_inputs = 12;  // ZI(1..6), then d/dt ZI(1..6)

  FrameBlock() = default;
  FrameBlock(int n_state, int n_force) : n_state_(n_state), n_force_(n_force) {}

  /// Room for `frames` rows: push() allocates nothing until then.
  void reserve(std::size_t frames) {
    t_.reserve(frames);
    state_.reserve(frames * static_cast<std::size_t>(n_state_));
    rates_.reserve(frames * static_cast<std::size_t>(n_state_));
    forces_.reserve(frames * static_cast<std::size_t>(n_force_));
    inputs_.reserve(frames * n_inputs);
  }
  std::size_t capacity() const { return t_.capacity(); }

  /// Appends a frame (y, ydot: n_state; force: n_force; zi, zid: 6 each).
  void push(const FrameView& f) {
    t_.push_back(f.t);
    state_.insert(state_.end(), f.y.begin(), f.y.end());
    rates_.insert(rates_.end(), f.ydot.begin(), f.ydot.end());
    forces_.insert(forces_.end(), f.force.begin(), f.force.end());
    inputs_.insert(inputs_.end(), f.zi.begin(), f.zi.end());
    inputs_.insert(inputs_.end(), f.zid.begin(), f.zid.end());
  }

  std::size_t size() const { return t_.size(); }
  bool empty() const { return t_.empty(); }
  int n_state() const { return n_state_; }
  int n_force() const { return n_force_; }

  FrameView operator[](std::size_t i) const {
    const std::size_t ns = static_cast<std::size_t>(n_state_), nf = static_cast<std::size_t>(n_force_);
    const double* in = inputs_.data() + i * n_inputs;
    return {t_[i],
            {state_.data() + i * ns, ns},
            {rates_.data() + i * ns, ns},
            {forces_.data() + i * nf, nf},
            {in, 6},
            {in + 6, 6}};
  }
  FrameView front() const { return (*this)[0]; }
  FrameView back() const { return (*this)[size() - 1]; }

  // the blocks, row-major
  const std::vector<double>& t() const { return t_; }       // (frames)
  const std::vector<double>& state() const { return state_; }   // (frames × n_state)
  const std::vector<double>& rates() const { return rates_; }   // (frames × n_state)
  const std::vector<double>& forces() const { return forces_; } // (frames × n_force)
  const std::vector<double>& inputs() const { return inputs_; } // (frames × 12)

  class const_iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = FrameView;
    using difference_type = std::ptrdiff_t;
    const_iterator() = default;
    const_iterator(const FrameBlock* b, std::size_t i) : b_(b), i_(i) {}
    FrameView operator*() const { return (*b_)[i_]; }
    const_iterator& operator++() { ++i_; return *this; }
    const_iterator operator++(int) { auto c = *this; ++i_; return c; }
    difference_type operator-(const const_iterator& o) const {
      return static_cast<difference_type>(i_) - static_cast<difference_type>(o.i_);
    }
    bool operator==(const const_iterator& o) const { return i_ == o.i_; }
   private:
    const FrameBlock* b_ = nullptr;
    std::size_t i_ = 0;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size()}; }

 private:
  int n_state_ = 0, n_force_ = 0;
  std::vector<double> t_, state_, rates_, forces_, inputs_;
};

/// A spring that went to zero force (Section 3.3.6), or a centre plate that lifted in roll.
struct Separation {
  enum class Kind {
    spring,             // the spring's force went to zero (a wheel off its rail, ...)
    centre_plate_lift,  // the roll moment F6 | F12 reached MCPL: the centre plate tips on its rim
  };
  int spring = 0;     // spring number, 1-based as in Section 4.1 (6 or 12 for a lift)
  double t = 0.0;     // s
  Kind kind = Kind::spring;
};

/// A named initial deflection, printed as in Figure 4.6 / 5.6 ("Z(1)", "THETA").
struct InitialDeflection {
  std::string name;
  double value = 0.0;
};

/// Why a run stopped early.
struct Failure {
  double t = 0.0;
  std::string dof;       // DOF name, e.g. "Z3" or "ETA1"
  std::string message;
};

struct Results {
  std::vector<InitialDeflection> initial_deflections;
  std::vector<Separation> separations;      // first 100
  FrameBlock debug;                         // every step in STARDB..STOPDB when DEBUG
  FrameBlock history;                       // print schedule in STARTM..STOPTM
  // column names of the blocks
  std::vector<std::string> state_names;     // (n_state) "X1'" velocity, "X1" displacement, ...
  std::vector<std::string> rate_names;      // (n_state) "X1''", "X1'", ...
  std::vector<std::string> force_names;     // (n_force)
  std::vector<std::string> input_names;     // (12) "ZI(1)".."ZI(6)", "ZI'(1)".."ZI'(6)"
  std::optional<Failure> failure;           // set when the run blew up
  bool interrupted = false;                 // RunOptions::cancel stopped the run early
  long steps = 0;                           // integration steps taken
};

}  // namespace frate
