# The animation operators plugin (chartoon.operators): cut, copy, paste, time and value scaling, flips, smoothing, tremble, sharpen, speed, exaggerate, simplify, combine, shift.
chartoon_add_plugin(chartoon-operators
  plugin.cpp
  slice_support.cpp
  edit_operators.cpp
  time_operators.cpp
  value_operators.cpp
  filter_operators.cpp
  combine_operator.cpp)
