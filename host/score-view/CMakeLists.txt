# chartoon-score-view: the Animation Editor's score without wx — where staves, knots, the ruler and label tracks lie, what is under the pointer, and drawing it all with Cairo (shown by the studio, measured by the bench, checked against a golden).
add_library(chartoon-score-view STATIC
  src/score_layout.cpp
  src/score_painter.cpp)
target_include_directories(chartoon-score-view PUBLIC include)
target_link_libraries(chartoon-score-view PUBLIC chartoon-core chartoon-sdk PkgConfig::CAIRO PRIVATE chartoon_warnings)
