#pragma once
// The Student-t distribution's quantile, for predictive intervals from a few samples: a new draw
// from a normal whose mean and variance were estimated from n samples lies within
// t_{n-1}(p) * sd * sqrt(1 + 1/n) of their mean with probability p (the normal quantile would
// be over-confident: 3 sigmas from 32 samples hold 99.78 %, not 99.87 %, of new draws).

namespace auvplan::detail {

/// The standard normal distribution function Φ(z).
double normal_cdf(double z);

/// The quantile of Student's t with `dof` degrees of freedom (dof > 0) at probability p in (0, 1).
double student_t_quantile(double p, double dof);

/// How many times its normal-theory width the predictive interval of a new draw is, when the
/// normal's mean and variance come from `samples` draws (>= 2), at `sigmas` normal sigmas (> 0):
/// t_{samples-1}(Φ(sigmas)) * sqrt(1 + 1/samples) / sigmas.
double predictive_widening(double sigmas, int samples);

}  // namespace auvplan::detail
