# The tracker formats plugin (chartoon.formats-trackers): importers for what face trackers export, starting with Live Link Face's CSV takes.
chartoon_add_plugin(chartoon-formats-trackers plugin.cpp live_link_csv.cpp)
