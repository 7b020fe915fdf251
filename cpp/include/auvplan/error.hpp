#pragma once
// One exception hierarchy for misuse and bad data. Ordinary outcomes (infeasible, budget
// exhausted, time limit) are never exceptions: they are Status values in results.
// Invalid arguments throw std::invalid_argument naming the argument and its value.
#include <stdexcept>
#include <string>

namespace auvplan {

/// Base of every auvplan-specific error (Python: auvplan.AuvplanError).
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A query outside a current field's domain under OutOfDomain::Error.
class DomainError : public Error {
public:
    using Error::Error;
};

/// A leg planned past the current data's times under OutOfDomain::Error (Python: DomainError).
/// The mission supervisor, whose data cover the battery, takes it as a leg the battery cannot
/// finish.
class DataTimesError : public DomainError {
public:
    using DomainError::DomainError;
};
/// A failure inside a third-party solver that is not an ordinary outcome.
class SolverError : public Error {
public:
    using Error::Error;
};

}  // namespace auvplan
