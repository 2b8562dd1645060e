# chartoon-websocket: a WebSocket server that sends the same text to every browser connected (Boost.Beast), and a face's frames served through it in the ascii protocol, for `chartoon play --serve-ws` and the web player's live mode (docs/web.md).
add_library(chartoon-websocket STATIC src/broadcaster.cpp src/handshake.cpp src/frame_server.cpp)
target_include_directories(chartoon-websocket PUBLIC include)
target_link_libraries(chartoon-websocket PUBLIC chartoon-sdk PRIVATE Boost::headers Threads::Threads chartoon_warnings)
