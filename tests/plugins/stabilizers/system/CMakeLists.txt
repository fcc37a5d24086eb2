# System tests: the stabilizers on the simulated Phantom Premium profile with
# a hand operator, through the whole engine (device, bullet collision,
# servo loop, recorder) and the benchmark's stability classifier.
haptic_add_test(NAME test_stabilizers_system SOURCES test_stabilizers_system.cpp LIBRARIES haptic::bench PLUGINS ALL)
haptic_add_test(NAME test_energy_guard SOURCES test_energy_guard.cpp LIBRARIES haptic::bench PLUGINS ALL)
haptic_add_test(NAME test_tdpa_options SOURCES test_tdpa_options.cpp LIBRARIES haptic::bench PLUGINS ALL)
# The mechanisms behind the seed's claims that fail (docs/mechanisms.md).
haptic_add_test(NAME test_sfa_offset_growth SOURCES test_sfa_offset_growth.cpp LIBRARIES haptic::bench PLUGINS ALL)
haptic_add_test(NAME test_extended_sfa_first_cycle SOURCES test_extended_sfa_first_cycle.cpp LIBRARIES haptic::bench PLUGINS ALL)
haptic_add_test(NAME test_extended_sfa_rebound SOURCES test_extended_sfa_rebound.cpp LIBRARIES haptic::bench PLUGINS ALL)
haptic_add_test(NAME test_thermal_push_through SOURCES test_thermal_push_through.cpp LIBRARIES haptic::bench PLUGINS ALL)
