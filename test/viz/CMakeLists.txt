# What the live views and recordings draw (common/viz) and an agent's map as a Scene.
sgraphs_add_test(viz_tests SOURCES foxglove_json_test.cpp map_scene_test.cpp
                 LIBS sgraphs_viz sgraphs_agent_daemon nlohmann_json::nlohmann_json LABELS unit)
