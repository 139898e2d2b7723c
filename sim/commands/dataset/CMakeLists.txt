# sim/commands/dataset: `robostral-sim dataset policy`, the diffusion policy's training set
# (docs/policy.md, "Training data"), and `dataset vlm`, the navigation VLM's fine-tuning data
# (docs/vlm.md, "Training data"). A library of its own so the tests reach its parts.
robostral_library(robostral_sim_dataset
  SOURCES dataset_options.cpp dataset_robot.cpp chunk_rollout.cpp perturbation.cpp episode_world.cpp
          sample_labeller.cpp sample_record.cpp tar_writer.cpp shard_parts.cpp dataset_manifest.cpp
          manifest_files.cpp vlm_options.cpp vlm_rollout.cpp vlm_record.cpp vlm_manifest.cpp vlm_command.cpp
          dataset_command.cpp
  PUBLIC robostral_sim_expert robostral_sim_expert_server robostral_sim_vlm_run robostral_planner robostral_sim_render
         robostral_core CLI11::CLI11 nlohmann_json::nlohmann_json OpenCV::core
  PRIVATE OpenCV::imgproc)
target_compile_definitions(robostral_sim_dataset PRIVATE ROBOSTRAL_VERSION="${PROJECT_VERSION}")
