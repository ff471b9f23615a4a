# The recordings and live views: the MCAP writer read back by the project's reader and walked
# from the spec (unit); an agent's map.mcap checked by @mcap/core and the Foxglove schemas
# (integration, test/viz/clients).
if(TARGET sgraphs_viz AND TARGET sgraphs_ros_input)
  sgraphs_add_test(viz_tests SOURCES mcap_writer_test.cpp
                   LIBS sgraphs_viz sgraphs_ros_input PkgConfig::ZSTD PkgConfig::LZ4 LABELS unit)
  target_include_directories(viz_tests PRIVATE ${PROJECT_SOURCE_DIR})
endif()
