// Whether a file is a sound, judged by decoding it (libavformat and libavcodec), not by its
// name: what `export-web` copies into a site and `validate` approves must be one
// (docs/web.md, "Export").
#pragma once

#include <filesystem>
#include <string>

namespace chartoon::player {

struct SoundCheck {
    std::string problem;   // empty: a sound browsers play, whose first frames decode
    std::string container; // as FFmpeg names it ("wav", "ogg", "mp3", …)
    std::string codec;     // of its sound
    std::string extension; // the file name's ending for what it is (".wav", ".ogg", ".m4a", …)
};

// Reads the container and decodes the first frames of its sound. A file of another kind
// (text, a picture, a video without sound, a container browsers do not play) has a problem
// saying which.
SoundCheck checkSound(const std::filesystem::path& file);

} // namespace chartoon::player
