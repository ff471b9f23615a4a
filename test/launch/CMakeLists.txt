sgraphs_add_test(launch_test SOURCES launch_test.cpp LIBS sgraphs_launch LABELS unit)
