#pragma once
// A guard for objects that one thread at a time may use (the supervisors release the GIL).
#include <mutex>
#include <string>
#include <unordered_set>

#include "auvplan/error.hpp"

namespace auvplan::glue {

/// Marks an object as inside a call for the guard's lifetime; a second, concurrent call on the
/// same object (from another thread, the GIL being released) is refused.
class InUse {
public:
    InUse(const void* object, const char* call) : object_(object) {
        const std::lock_guard<std::mutex> lock(mutex());
        if (!busy().insert(object).second)
            throw Error(std::string(call) + ": the object is in use by another thread (one mission, one thread at a "
                        "time: give each thread its own, or wait for the other call to return)");
    }
    ~InUse() {
        const std::lock_guard<std::mutex> lock(mutex());
        busy().erase(object_);
    }
    InUse(const InUse&) = delete;
    InUse& operator=(const InUse&) = delete;

private:
    static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    static std::unordered_set<const void*>& busy() {
        static std::unordered_set<const void*> s;
        return s;
    }
    const void* object_;
};

}  // namespace auvplan::glue
