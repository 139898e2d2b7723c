# Unit tests of the Python tools under tools/, run with Debian's interpreter (python3-torch is in
# scripts/packages.txt, so these tests run everywhere the project builds; they are not skipped).
add_test(NAME rl.cispo COMMAND /usr/bin/python3 -m unittest -v test_cispo
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# No __pycache__ in the source tree.
set_tests_properties(rl.cispo PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)

# tools/vlm/packing.py: a packed episode trains a small transformer exactly as its per-step samples do.
# tools/vlm/pack.py: Qwen2.5-VL's token rules, and a data set folder packed one tree per episode.
add_test(NAME vlm.packing COMMAND /usr/bin/python3 -m unittest -v test_packing
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME vlm.pack COMMAND /usr/bin/python3 -m unittest -v test_pack WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(vlm.packing vlm.pack PROPERTIES LABELS unit TIMEOUT 120
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1")

# tools/policy/train.py on a tiny synthetic data set (needs python3-pil, scripts/packages.txt): the
# smoke training, export, resume and SIGTERM tests, and two DDP processes (gloo) under torchrun.
add_test(NAME policy.train COMMAND /usr/bin/python3 -m unittest -v test_policy_train.PolicyTrainTest
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME policy.train_ddp COMMAND /usr/bin/python3 -m unittest -v test_policy_train.PolicyTrainDdpTest
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(policy.train policy.train_ddp PROPERTIES LABELS unit TIMEOUT 180
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1")

# tools/rl/toy_server.py, toy_policy.py and train_loop.py's update, in-process (no socket): answers
# that are candidates with the network's log-probabilities, seeded sampling, reloaded weights, and one
# CISPO update on a hand-made rollout folder moving probability toward the positive advantage.
add_test(NAME rl.toy_policy COMMAND /usr/bin/python3 -m unittest -v test_toy_rl
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(rl.toy_policy PROPERTIES LABELS unit TIMEOUT 120
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1")
