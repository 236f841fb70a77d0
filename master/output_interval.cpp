#include "master/output_interval.hpp"

#include <cmath>
#include <exception>

namespace rotorsim::master {

std::size_t steps_per_output(double interval, double step) {
    if (!(interval > 0) || !(step > 0) || !std::isfinite(interval)) return 0;
    const double k = interval / step, rounded = std::round(k);
    if (rounded < 1 || std::abs(k - rounded) > 1e-9 * rounded || rounded > 1e15) return 0;
    return static_cast<std::size_t>(rounded);
}

DecimatingWriter::DecimatingWriter(std::unique_ptr<ResultWriter> inner, double interval, double step)
    : inner_(std::move(inner)), interval_(interval), half_step_(0.5 * step) {}

DecimatingWriter::~DecimatingWriter() {
    try {
        close();
    } catch (const std::exception&) {
        // Already failing (the exception path): the first error is the one reported.
    }
}

void DecimatingWriter::begin_row(double time) {
    time_ = time;
    row_.clear();
}

void DecimatingWriter::forward(double time, const Row& row) {
    inner_->begin_row(time);
    for (const auto& v : row) {
        if (auto* d = std::get_if<double>(&v)) inner_->real(*d);
        else if (auto* i = std::get_if<long>(&v)) inner_->integer(*i);
        else inner_->text(std::get<std::string>(v));
    }
    inner_->end_row();
}

void DecimatingWriter::end_row() {
    if (first_) {
        first_ = false;
        t0_ = time_;
        next_ = t0_;
    }
    // Rows lie on t0 + i*h, so the one due at t0 + j*DT is within rounding of it and its
    // neighbours are a whole step away: half a step tells them apart without any drift.
    if (time_ >= next_ - half_step_) {
        forward(time_, row_);
        const double j = std::floor((time_ - t0_ + half_step_) / interval_) + 1;
        next_ = t0_ + j * interval_;
        held_ = false;
    } else {
        held_time_ = time_;
        std::swap(held_row_, row_);
        held_ = true;
    }
}

void DecimatingWriter::close() {
    if (closed_) return;
    closed_ = true;
    if (held_) {
        held_ = false;
        forward(held_time_, held_row_);
    }
    inner_->close();
}

}  // namespace rotorsim::master
