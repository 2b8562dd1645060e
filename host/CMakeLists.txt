# The programs: the wx-free editing core (host/core) and the chartoon command (host/cli).
add_subdirectory(core)
add_subdirectory(cli)
