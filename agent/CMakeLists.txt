# agent/input: what an agent consumes (SensorSource). agent/slam: the S-Graph pipeline (pure
# core). agent/fusion: peers' maps in ours (pure). agent/daemon: the sgraphs-agent daemon.
add_subdirectory(input)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/slam/CMakeLists.txt)
  add_subdirectory(slam)
endif()
add_subdirectory(fusion)
add_subdirectory(daemon)
