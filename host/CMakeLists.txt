# The programs: the wx-free editing core (host/core), source-to-face mapping (host/mapping), the Face Player engine (host/player), the chartoon command (host/cli), the score of the Animation Editor without wx (host/score-view), the studio (host/studio), the player window (host/player-window) and what the two windows share (host/wx-canvas).
add_subdirectory(core)
add_subdirectory(mapping)
add_subdirectory(player)
add_subdirectory(cli)
add_subdirectory(score-view)
add_subdirectory(wx-canvas)
add_subdirectory(studio)
add_subdirectory(player-window)
