# sim/commands: robostral-sim as a user runs it.
# `robostral-sim soak`: a short soak passes with a full report; a daemon killed mid-soak fails it.
robostral_test(NAME soak_test SOURCES soak_test.cpp LIBS nlohmann_json::nlohmann_json
               LABEL integration REALTIME TIMEOUT 400)
target_compile_definitions(soak_test PRIVATE ROBOSTRAL_SIM="$<TARGET_FILE:robostral-sim>")
add_dependencies(soak_test robostral-navd robostral-sim)
# `robostral-sim eval --policy both --fov-error 0.2` through the command's own code.
robostral_test(NAME eval_policies_test SOURCES eval_policies_test.cpp LIBS robostral_sim_eval_commands
               LABEL integration TIMEOUT 300)
# `robostral-sim eval --scene` and `episodes --scene` with generated scenes: the episodes split across
# a scene list, and an episode file naming generated:S evaluated in teleport mode.
robostral_test(NAME eval_scenes_test SOURCES eval_scenes_test.cpp LIBS robostral_sim_eval_commands
               LABEL integration TIMEOUT 300)
# `robostral-sim dataset policy`: repeatable bytes, --shard unions, shards Python's tarfile and
# tools/policy/train.py read (Debian's python3-torch and python3-pil).
add_test(NAME sim.dataset_command COMMAND /usr/bin/python3 -m unittest -v test_dataset_command
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(sim.dataset_command PROPERTIES LABELS integration TIMEOUT 300
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1;ROBOSTRAL_SIM=$<TARGET_FILE:robostral-sim>")
# Exported dataset vlm episodes train a small transformer the same packed (tools/vlm/pack.py) as naive.
add_test(NAME sim.packing_export COMMAND /usr/bin/python3 -m unittest -v test_packing_export
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(sim.packing_export PROPERTIES LABELS integration TIMEOUT 300
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1;ROBOSTRAL_SIM=$<TARGET_FILE:robostral-sim>")
# `robostral-sim dataset vlm`: repeatable bytes, --shard unions, bad options exit 2.
robostral_test(NAME dataset_vlm_test SOURCES dataset_vlm_test.cpp LIBS nlohmann_json::nlohmann_json
               LABEL integration TIMEOUT 300)
target_compile_definitions(dataset_vlm_test PRIVATE ROBOSTRAL_SIM="$<TARGET_FILE:robostral-sim>")
add_dependencies(dataset_vlm_test robostral-sim)
# `robostral-sim eval --vlm` against a scripted OpenAI-compatible server: each answer format, a server
# that says STOP, answers garbage, too late or not at all, in teleport and full mode.
robostral_test(NAME eval_vlm_test SOURCES eval_vlm_test.cpp
               LIBS robostral_sim_vlm_run robostral_config nlohmann_json::nlohmann_json OpenCV::imgcodecs
                    PkgConfig::CPP_HTTPLIB Threads::Threads
               LABEL integration TIMEOUT 300)
target_compile_definitions(eval_vlm_test PRIVATE ROBOSTRAL_SIM="$<TARGET_FILE:robostral-sim>")
add_dependencies(eval_vlm_test robostral-sim)
# `robostral-sim rollouts` against a scripted server with log-probabilities: records, rewards,
# advantages, repeatable bytes, shards.
robostral_test(NAME rollouts_test SOURCES rollouts_test.cpp
               LIBS robostral_sim_rollouts nlohmann_json::nlohmann_json PkgConfig::CPP_HTTPLIB Threads::Threads
               LABEL integration TIMEOUT 300)
target_compile_definitions(rollouts_test PRIVATE ROBOSTRAL_SIM="$<TARGET_FILE:robostral-sim>")
add_dependencies(rollouts_test robostral-sim)
