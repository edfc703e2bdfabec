// A sensor frame as the Python dict Env returns and Controller.step takes.
#pragma once

#include <pybind11/pybind11.h>

#include "core/types.h"

namespace locomod::python {

/// Every field of LocomodSensorFrame by its C name; per-leg fields cut to leg_count.
pybind11::dict frame_to_dict(const SensorFrame& f);
/// The inverse of frame_to_dict; KeyError for a missing field, ValueError for too many legs.
SensorFrame dict_to_frame(const pybind11::dict& d);

}  // namespace locomod::python
