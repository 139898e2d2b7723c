# policy/: waypoint → action chunk. The geometric policy, the diffusion sampler, the denoiser
# interface and its TorchScript backend (docs/policy.md).
robostral_library(robostral_policy
  SOURCES
    reanchor.cpp
    chunk_motion.cpp
    geometric_policy.cpp
    noise_scheduler.cpp
    diffusion_sampler.cpp
    frame_tensor.cpp
    diffusion_policy.cpp
    fallback_policy.cpp
    policy_loop.cpp
    torchscript_backend.cpp
    policy_factory.cpp
  PUBLIC robostral_core robostral_rt OpenCV::core
  PRIVATE OpenCV::imgproc)

# The TorchScript backend. robostral_policy_torchscript holds TorchScriptDenoiser for the reference
# tests and the benchmark; librobostral_torchscript.so wraps it for the daemon, which opens it only
# for `policy.kind: diffusion` (policy/torchscript_backend.hpp), so a geometric-policy daemon never
# maps libtorch. libtorch is optional: Debian's libtorch-dev ships TorchConfig.cmake under
# /usr/lib/<arch>/cmake/Torch, which find_package searches without hints; ROBOSTRAL_TORCH=OFF or a
# missing libtorch builds a stand-in class that reports "unavailable" and no library (the daemon
# then says how to get it, and the TorchScript tests skip).
option(ROBOSTRAL_TORCH "Build the TorchScript denoiser when libtorch is found" ON)
if(ROBOSTRAL_TORCH)
  find_package(Torch QUIET)
endif()
if(ROBOSTRAL_TORCH AND Torch_FOUND)
  message(STATUS "policy: TorchScript denoiser with libtorch ${Torch_VERSION}")
  robostral_library(robostral_policy_torchscript
    SOURCES torchscript_denoiser.cpp
    PUBLIC robostral_core
    PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
  set_target_properties(robostral_policy_torchscript PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # Its own package: a robot with the geometric policy needs neither it nor libtorch.
  robostral_plugin(robostral_torchscript torchscript_plugin.cpp robostral_policy_torchscript COMPONENT torchscript)
  target_compile_definitions(robostral_policy PRIVATE
                             ROBOSTRAL_TORCHSCRIPT_BUILD_PATH="$<TARGET_FILE:robostral_torchscript>")
  add_dependencies(robostral_policy robostral_torchscript)  # whatever makes a policy can open it
else()
  message(STATUS "policy: libtorch not found, the TorchScript denoiser reports unavailable")
  robostral_library(robostral_policy_torchscript
    SOURCES torchscript_denoiser_unavailable.cpp
    PUBLIC robostral_core)
endif()
