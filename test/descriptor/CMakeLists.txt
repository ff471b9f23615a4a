sgraphs_add_test(descriptor_tests
  SOURCES room_keyframe_test.cpp scan_context_test.cpp scan_context_codec_test.cpp
          room_scans_test.cpp
  LIBS sgraphs_descriptor sgraphs_cloud_io
  LABELS unit)
target_include_directories(descriptor_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
