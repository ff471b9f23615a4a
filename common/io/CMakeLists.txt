# sgraphs_cloud_io: PLY/PCD reading and writing. PCL is a private dependency, seen only by
# cloud_io.cpp, so that users of the header do not pay PCL's compile time.
# PCL's config pulls in VTK, whose MPI::MPI_C target needs the C language enabled.
enable_language(C)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
add_library(sgraphs_cloud_io cloud_io.cpp)
target_link_libraries(sgraphs_cloud_io PUBLIC sgraphs_common PRIVATE ${PCL_LIBRARIES})
target_include_directories(sgraphs_cloud_io PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(sgraphs_cloud_io PRIVATE ${PCL_DEFINITIONS})
sgraphs_warnings(sgraphs_cloud_io)
