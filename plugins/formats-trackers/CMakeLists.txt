# The tracker formats plugin (chartoon.formats-trackers): importers for what face trackers export — Live Link Face takes and OpenFace FeatureExtraction, both CSV.
chartoon_add_plugin(chartoon-formats-trackers plugin.cpp csv.cpp live_link_csv.cpp openface_csv.cpp)
