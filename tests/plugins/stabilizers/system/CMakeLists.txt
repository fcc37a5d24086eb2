# System tests: the stabilizers on the simulated Phantom Premium profile with
# a hand operator, through the whole engine (device, bullet collision,
# servo loop, recorder) and the benchmark's stability classifier; with the
# mechanisms behind the seed's claims that fail (docs/mechanisms.md):
# test_sfa_offset_growth, test_extended_sfa_first_cycle,
# test_extended_sfa_rebound, test_thermal_push_through.
haptic_add_test(NAME test_stabilizers_system
  SOURCES test_stabilizers_system.cpp test_energy_guard.cpp test_tdpa_options.cpp
          test_sfa_offset_growth.cpp test_extended_sfa_first_cycle.cpp test_extended_sfa_rebound.cpp
          test_thermal_push_through.cpp
  LIBRARIES haptic::bench
  PLUGINS ALL)
