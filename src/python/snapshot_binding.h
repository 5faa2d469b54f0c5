#pragma once
// gouge::Snapshot in Python: a class whose array attributes are numpy views of the C++ vectors
// (no copy; the arrays keep the snapshot alive).
#include <pybind11/pybind11.h>

#include "core/snapshot.h"

namespace gouge::python {

// Hands the snapshot to Python (moved, not copied).
pybind11::object snapshot_to_python(Snapshot&& snapshot);

}  // namespace gouge::python
