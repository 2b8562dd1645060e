# The programs: the wx-free editing core (host/core), the Face Player engine (host/player) and the chartoon command (host/cli).
add_subdirectory(core)
add_subdirectory(player)
add_subdirectory(cli)
