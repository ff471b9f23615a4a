# ROS inputs: decoders, recording readers and RosSource (unit), and recordings written by
# writers outside the project played through sgraphs-agent (integration).
find_package(SQLite3 REQUIRED)
sgraphs_add_test(ros_input_tests
                 SOURCES point_cloud2_test.cpp cdr_test.cpp recording_readers_test.cpp ros_source_test.cpp
                 LIBS sgraphs_ros_input PkgConfig::LZ4 PkgConfig::ZSTD SQLite::SQLite3 LABELS unit)
target_include_directories(ros_input_tests PRIVATE ${PROJECT_SOURCE_DIR})
