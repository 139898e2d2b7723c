# sim/commands/rollouts: rewards, advantages, the sampling fields and seeds, the records' parts.
robostral_test(NAME sim_rollout_parts_test SOURCES rollout_parts_test.cpp
               LIBS robostral_sim_rollouts nlohmann_json::nlohmann_json LABEL unit)
