# The programs: the chartoon command (and, later, the wx-free editing core and the studio).
add_subdirectory(cli)
