// What lawrun accepts, in one place: every bound a scenario file and its inputs are checked
// against before anything runs, so that no file can make lawrun run out of memory, fill the disk
// or run without end. `lawrun --help` states them (main.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "output/csv.hpp"

namespace lawrun::limits {

// The scenario file, the derivation report and the plot templates: regular files of at most this.
constexpr std::uintmax_t kMaxInputBytes = 4u << 20;

// Every number of a scenario file (initial conditions, grid ranges, sweep values, amplitudes,
// durations, bounds): finite and at most this in magnitude, which keeps the plots' ranges and
// gnuplot's arithmetic far from overflow.
constexpr double kMaxMagnitude = 1e6;

// A scenario's or region's name is a folder name: [A-Za-z0-9_-], at most this long.
constexpr std::size_t kMaxNameLength = 100;
// A sweep point's folder name ("eps0.1_g1"), at most this long.
constexpr std::size_t kMaxPointLabelLength = 100;

// Output rows of one run's CSV file (duration / output_dt): lawsim's cap, shared.
constexpr double kMaxRowsPerRun = static_cast<double>(lawsim::kMaxTrajectoryRows);
// Output rows of all runs together: with ~15 columns of ~12 characters, about 2 GB of CSV.
constexpr double kMaxRowsTotal = 1e7;

// [run] max_steps: the integrator's accepted steps per run, which bound each run's time.
constexpr long kMaxStepsPerRun = 10'000'000;
// "sampled:HZ": samples per unit of time.
constexpr double kMaxSampleRate = 1e6;

// The sweep's points (the product of its axes' lengths).
constexpr std::size_t kMaxSweepPoints = 1'000;
// A region's grid, per law and sweep point: each point is a simulation.
constexpr std::size_t kMaxGridSize = 10'000;
// A region picture has one panel per value of the grid's third state.
constexpr int kMaxSlices = 12;
// Simulations of the whole file: the scenarios' runs and the regions' grid points.
constexpr std::size_t kMaxRuns = 1'000'000;

}  // namespace lawrun::limits
