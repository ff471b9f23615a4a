# sgraphs_foxglove: a Foxglove WebSocket server (foxglove.websocket.v1, JSON channels) over
# websocketpp and standalone asio, and the view of Scenes that sgraphs-monitor --foxglove runs.
find_package(websocketpp CONFIG REQUIRED)
add_library(sgraphs_foxglove foxglove_protocol.cpp foxglove_server.cpp foxglove_view.cpp)
target_include_directories(sgraphs_foxglove PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(sgraphs_foxglove PRIVATE ASIO_STANDALONE)
target_link_libraries(sgraphs_foxglove PUBLIC sgraphs_viz
                      PRIVATE websocketpp::websocketpp nlohmann_json::nlohmann_json Threads::Threads)
sgraphs_warnings(sgraphs_foxglove)
