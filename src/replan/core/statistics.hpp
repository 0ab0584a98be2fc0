#pragma once
// The quantile and median every part of replan reports (run summaries, experiment tables,
// arm reports, benchmarks), so that "p99" and "median" mean the same everywhere.
#include <vector>

namespace replan {

// The p-quantile (p in [0, 1], clamped) by linear interpolation between the closest ranks:
// with the n values sorted as x[0] <= ... <= x[n-1] and h = p (n - 1), the result is
// x[floor(h)] + (h - floor(h)) (x[floor(h) + 1] - x[floor(h)]). This is numpy's default
// (numpy.quantile(..., method='linear'), R's type 7). Infinite values are allowed: an
// interpolation towards +inf is +inf, and a quantile that falls exactly on a value is that
// value. NaN for no values.
double quantile(std::vector<double> values, double p);

// quantile(values, 0.5): the middle value, or the mean of the two middle values for an even
// count; +inf propagates (a median that falls on failed runs counted as +inf is +inf).
double median(std::vector<double> values);

}  // namespace replan
