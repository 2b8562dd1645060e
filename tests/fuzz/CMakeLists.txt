# chartoon-fuzz, a mutation fuzzer for every file reader, and one short CTest run per reader (label "fuzz"; docs/fuzzing.md).
add_executable(chartoon-fuzz fuzz_readers.cpp)
target_link_libraries(chartoon-fuzz PRIVATE chartoon-sdk chartoon-core chartoon-mapping chartoon-player chartoon-test-support chartoon_warnings)
# Faces and parts need the component types of the first-party plugins.
add_dependencies(chartoon-fuzz chartoon-polyline chartoon-polygon chartoon-ellipse chartoon-image
  chartoon-point-skeleton chartoon-edge-skeleton chartoon-composite chartoon-operators chartoon-formats-native chartoon-formats-trackers chartoon-formats-lipsync chartoon-formats-live2d chartoon-formats-images chartoon-formats-video chartoon-formats-lottie
  chartoon-live-ascii chartoon-live-trackers chartoon-live-vmc)

foreach(reader face part profile animation movie xml import map live expression)
  add_test(NAME fuzz-${reader}
    COMMAND chartoon-fuzz ${reader}
      --corpus ${PROJECT_SOURCE_DIR}/repertoire ${PROJECT_SOURCE_DIR}/tests/data
      --seconds 8 --seed 1)
  set_tests_properties(fuzz-${reader} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()

# chartoon-netfuzz: the player's network doors (live inputs over UDP and TCP, the WebSocket
# server) attacked on loopback while a performer or a viewer works; a short run of each in
# CTest (label "fuzz"; docs/fuzzing.md, "The network").
add_executable(chartoon-netfuzz fuzz_network.cpp)
target_link_libraries(chartoon-netfuzz PRIVATE chartoon-sdk chartoon-player chartoon-websocket chartoon-test-support chartoon_warnings)
add_dependencies(chartoon-netfuzz chartoon-polyline chartoon-polygon chartoon-ellipse chartoon-image chartoon-point-skeleton
  chartoon-edge-skeleton chartoon-composite chartoon-live-ascii chartoon-live-trackers chartoon-live-vmc)
foreach(door udp tcp websocket)
  add_test(NAME fuzz-net-${door} COMMAND chartoon-netfuzz ${door} --seconds 6 --seed 1)
  set_tests_properties(fuzz-net-${door} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
