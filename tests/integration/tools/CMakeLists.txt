# The Python tools under tools/ with real processes (Debian's /usr/bin/python3 and python3-torch).

# tools/rl: toy_server.py as a process sampled by robostral-sim rollouts (the planner's parser accepts
# every answer, the trainer recomputes the server's logprobs from the stored request), and two
# updates of train_loop.py end to end.
add_test(NAME rl.toy_loop COMMAND /usr/bin/python3 -m unittest -v test_toy_rl_loop
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(rl.toy_loop PROPERTIES LABELS integration TIMEOUT 300
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1;ROBOSTRAL_SIM=$<TARGET_FILE:robostral-sim>")
