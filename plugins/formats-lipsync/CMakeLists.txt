# The lip-sync formats plugin (chartoon.formats-lipsync): Rhubarb Lip Sync's mouth cues (TSV, XML, JSON), Papagayo documents and Audacity label tracks, as label tracks and one channel per mouth shape.
chartoon_add_plugin(chartoon-formats-lipsync plugin.cpp mouth_cues.cpp rhubarb.cpp papagayo.cpp audacity_labels.cpp)
target_link_libraries(chartoon-formats-lipsync PRIVATE nlohmann_json::nlohmann_json)
