// What the operators share: the channels a call selects and the knots of its slice.
#pragma once

#include <chartoon/operator.hpp>

#include <functional>

namespace chartoon::operators {

// The slice's end, made finite: at most the animation's end.
double sliceEnd(const Animation& a, const OperatorCall& call);
// Splits the channel at t0 and t1 where they fall inside its knots, so that changes stay
// within the slice.
void splitSlice(Channel& c, double t0, double t1);
bool inSlice(const Knot& k, double t0, double t1);
// Runs fn on every selected channel that has knots.
void forSelected(Animation& a, const OperatorCall& call, const std::function<void(Channel&)>& fn);
// Keeps knots in time order after times were changed.
void sortKnots(Channel& c);

OperatorType cutOperator();
OperatorType copyOperator();
OperatorType pasteOperator();
OperatorType shiftOperator();
OperatorType timeScaleOperator();
OperatorType flipTimeOperator();
OperatorType insertTimeOperator();
OperatorType changeSpeedOperator();
OperatorType valueScaleOperator();
OperatorType flipValueOperator();
OperatorType exaggerateOperator();
OperatorType smoothOperator();
OperatorType trembleOperator();
OperatorType sharpenOperator();
OperatorType simplifyOperator();
OperatorType combineOperator();

} // namespace chartoon::operators
