# unit tests for sim/
add_subdirectory(world)
add_subdirectory(robot)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(config)
add_subdirectory(vlm_run)
add_subdirectory(commands)
