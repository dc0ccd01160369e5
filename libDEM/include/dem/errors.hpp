// Errors thrown by libDEM. Every message names what was wrong and what is allowed.
#pragma once

#include <stdexcept>
#include <string>

namespace dem {

// Bad input: unknown model name, missing material, non-physical parameter.
// Thrown before any time step is taken.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The run cannot continue safely: time step above the hard bound, NaN, an
// overlap beyond the guard's bound. The message names the particle (global id)
// or the numbers compared and the likely cause.
class StabilityError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A file could not be written completely (disk full, file-size limit, permissions). The message
// names the file and the system's reason; the file that was there before is unchanged and no
// partial file is left (see dem/atomic_file.hpp).
class WriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace dem
