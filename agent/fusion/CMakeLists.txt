# sgraphs_fusion: peers' maps in ours, everything after the broker's Alignment (store of peers'
# vertices, alignment graph, refinement, import). Pure: no DDS, no sim; broker's plain types only.
find_package(Ceres 2.1 REQUIRED)

add_library(sgraphs_fusion
  peer_store.cpp
  alignment_graph.cpp
  peer_association.cpp
  refinement.cpp
  peer_import.cpp
  peer_fusion.cpp)
target_include_directories(sgraphs_fusion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_fusion PUBLIC sgraphs_slam sgraphs_common Ceres::ceres)
sgraphs_warnings(sgraphs_fusion)
