# models/: the weights the daemon ships. policy/ is the diffusion policy's default model
# (policy.diffusion.model_path when unset), found beside the installed bin/ (daemon/config/shipped_model.hpp).
install(FILES policy/model.pt policy/policy.yaml policy/README.md DESTINATION share/robostral/policy COMPONENT navd)
