# The evaluator's drawings (top-down episode maps, the summary plot) and the expert as the full mode
# uses it (included from CMakeLists.txt).
robostral_test(NAME sim_episode_map_test SOURCES sim_episode_map_test.cpp
               LIBS robostral_platforms_sim_render OpenCV::imgcodecs LABEL integration TIMEOUT 120)
robostral_test(NAME sim_summary_plot_test SOURCES sim_summary_plot_test.cpp
               LIBS robostral_platforms_sim_render LABEL integration TIMEOUT 120)
robostral_test(NAME sim_expert_contact_test SOURCES sim_expert_contact_test.cpp
               LIBS robostral_platforms_sim_expert LABEL integration TIMEOUT 120)
