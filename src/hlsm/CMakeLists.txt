# One library per module; dependencies point downwards only (docs/architecture.md).
add_subdirectory(core)
add_subdirectory(alfred)
add_subdirectory(env)
add_subdirectory(sim)
add_subdirectory(mapping)
add_subdirectory(lowlevel)
add_subdirectory(eval)
add_subdirectory(app)
