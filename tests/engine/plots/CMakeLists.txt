haptic_add_test(NAME test_plot_decimation SOURCES test_decimate.cpp LIBRARIES haptic::bench)
