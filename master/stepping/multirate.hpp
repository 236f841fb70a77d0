#pragma once
// Multirate stepping: a component with rate k takes one communication step of k base steps,
// [t_i, t_{i+k}], at every base index i that is a multiple of k. What the others see of it
// between its communication points is its outputs at the last one (held), or, with
// --extrapolate, its Real outputs extrapolated linearly from the last two (held until it has
// two). Its outputs at t_{i+k} are read right after its step but kept aside until the base grid
// reaches t_{i+k} (publish): nobody sees a value from the future.
#include <cstddef>
#include <vector>

#include "master/stepping/exchange.hpp"

namespace rotorsim::master::stepping {

class RateHold {
public:
    // `reads`: the component's read buffer right after initialization (its values at t0).
    RateHold(std::size_t k, const Buffer& reads, double t0) : k_(k), next_(reads), pub_(reads.r), t_pub_(t0) {}

    std::size_t k() const { return k_; }
    bool starts_at(std::size_t base_index) const { return base_index % k_ == 0; }
    bool ends_at(std::size_t base_index) const { return base_index % k_ == 0; }

    // Right after the component's step and fmi2Get: `reads` holds its outputs at the end of the
    // step; keep them for publish() and put the visible values back.
    void stash(Buffer& reads) { std::swap(reads, next_); }
    // The base grid has reached the end of the component's step (time t): its outputs there
    // become what the others see.
    void publish(Buffer& reads, double t) {
        reads = next_;
        prev_ = pub_;
        t_prev_ = t_pub_;
        pub_ = reads.r;
        t_pub_ = t;
        has_prev_ = true;
    }
    // The Real values visible at time t: held, or extrapolated from the last two points.
    void show(Buffer& reads, double t, bool extrapolate) const {
        if (!extrapolate || !has_prev_) return;
        const double w = (t - t_pub_) / (t_pub_ - t_prev_);
        for (std::size_t j = 0; j < reads.r.size(); ++j) reads.r[j] = pub_[j] + (pub_[j] - prev_[j]) * w;
    }

private:
    std::size_t k_;
    Buffer next_;                      // outputs at the end of the step in progress
    std::vector<double> pub_, prev_;   // Real values at the last two published points
    double t_pub_ = 0, t_prev_ = 0;
    bool has_prev_ = false;
};

}  // namespace rotorsim::master::stepping
