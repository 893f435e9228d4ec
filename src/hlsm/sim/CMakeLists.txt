# The simulator, one library per part, dependencies pointing downwards:
# scene <- world <- render <- replay <- assets <- sim (the Env implementation).
add_subdirectory(scene)
add_subdirectory(world)
add_subdirectory(render)
add_subdirectory(replay)
add_subdirectory(assets)

add_library(hlsm_sim sim_env.cpp)
target_link_libraries(hlsm_sim PUBLIC hlsm_sim_assets hlsm_sim_replay hlsm_sim_render hlsm_env)
