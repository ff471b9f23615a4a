# The Foxglove WebSocket server (tools/foxglove): the protocol against a raw WebSocket client, and
# the view of Scenes against @foxglove/ws-protocol's client (node, test/viz/clients).
if(TARGET sgraphs_foxglove)
  find_package(websocketpp CONFIG REQUIRED)
  sgraphs_add_test(foxglove_server_tests SOURCES foxglove_protocol_test.cpp foxglove_server_test.cpp foxglove_slow_client_test.cpp
                   LIBS sgraphs_foxglove websocketpp::websocketpp nlohmann_json::nlohmann_json Threads::Threads
                   LABELS unit)
  target_compile_definitions(foxglove_server_tests PRIVATE ASIO_STANDALONE)
  target_include_directories(foxglove_server_tests PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# The view through the Foxglove project's own client; fails (not skips) without node_modules.
if(TARGET sgraphs_foxglove AND TARGET sgraphs_viz)
  find_program(SGRAPHS_NODE node)
  if(NOT SGRAPHS_NODE)
    set(SGRAPHS_NODE node)
  endif()
  sgraphs_add_test(foxglove_view_tests SOURCES foxglove_view_test.cpp
                   LIBS sgraphs_foxglove nlohmann_json::nlohmann_json LABELS unit)
  target_compile_definitions(foxglove_view_tests PRIVATE SGRAPHS_NODE="${SGRAPHS_NODE}")
endif()
