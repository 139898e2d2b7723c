# unit tests for sim/vlm_run (the served VLM's options; its episodes: tests/integration/sim/commands/eval_vlm_test)
robostral_test(NAME served_vlm_test SOURCES served_vlm_test.cpp LIBS robostral_sim_vlm_run LABEL unit)
