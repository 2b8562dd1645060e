// chartoon.operators — provides the animation operators:
//   cut, copy, paste, shift          edit a time slice
//   time-scale, flip-time, speed     change timing
//   value-scale, flip-value, exaggerate   change values about the neutral
//   smooth, tremble, sharpen, simplify    filter (captured data, liveliness, steps, density)
//   combine                          a channel made from others
#include "slice_support.hpp"

#include <chartoon/plugin.hpp>

static void registerPlugin(chartoon::Registry& r) {
    using namespace chartoon::operators;
    for (auto make : {cutOperator, copyOperator, pasteOperator, shiftOperator, timeScaleOperator, flipTimeOperator, insertTimeOperator,
                      changeSpeedOperator, valueScaleOperator, flipValueOperator, exaggerateOperator, smoothOperator,
                      trembleOperator, sharpenOperator, simplifyOperator, combineOperator})
        r.addOperator(make());
}

CHARTOON_PLUGIN("chartoon.operators", "0.1.0", registerPlugin)
