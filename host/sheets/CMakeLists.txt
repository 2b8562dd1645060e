# chartoon-sheets: contact sheets — faces in rows, expressions in columns, each posed at its apex — for looking at a repertoire (the `contact-sheet` command, the expression goldens).
add_library(chartoon-sheets STATIC
  src/contact_sheet.cpp)
target_include_directories(chartoon-sheets PUBLIC include)
target_link_libraries(chartoon-sheets PUBLIC chartoon-core chartoon-sdk PRIVATE PkgConfig::CAIRO chartoon_warnings)
