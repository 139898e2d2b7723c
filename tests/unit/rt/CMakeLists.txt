# unit tests for rt/
robostral_test(NAME spsc_ring_test SOURCES spsc_ring_test.cpp LIBS robostral_rt LABEL unit TSAN TIMEOUT 300)
robostral_test(NAME triple_buffer_test SOURCES triple_buffer_test.cpp LIBS robostral_rt LABEL unit TSAN
               TIMEOUT 300)
robostral_test(NAME latency_histogram_test SOURCES latency_histogram_test.cpp LIBS robostral_rt LABEL unit)
robostral_test(NAME periodic_loop_test SOURCES periodic_loop_test.cpp LIBS robostral_rt LABEL unit)
robostral_test(NAME realtime_setup_test SOURCES realtime_setup_test.cpp LIBS robostral_rt LABEL unit TSAN)
robostral_test(NAME rt_no_allocation_test SOURCES no_allocation_test.cpp
               LIBS robostral_rt robostral_allocation_counter LABEL unit)
