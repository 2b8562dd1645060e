#include <chartoon/player/sound_probe.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <cstdio>
#include <map>
#include <memory>
#include <vector>

namespace chartoon::player {

namespace {

std::string avText(int err) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(err, buf, sizeof buf);
    return buf;
}

// The containers the web player's browsers play sound from (FFmpeg's demuxer names), and the
// ending a file of each is given.
const std::map<std::string, std::string> playedContainers = {{"wav", ".wav"},   {"ogg", ".ogg"}, {"mp3", ".mp3"},
                                                             {"flac", ".flac"}, {"aac", ".aac"}, {"mov,mp4,m4a,3gp,3g2,mj2", ".m4a"},
                                                             {"matroska,webm", ".webm"}};

// What FFmpeg's own probe takes the file for, by its first bytes ("piped png sequence"), for
// the message; empty when nothing reads it.
std::string whatItIs(const std::filesystem::path& file) {
    std::vector<unsigned char> head(4096 + AVPROBE_PADDING_SIZE, 0);
    FILE* f = std::fopen(file.c_str(), "rb");
    if (!f) return {};
    const std::size_t n = std::fread(head.data(), 1, 4096, f);
    std::fclose(f);
    AVProbeData probe{};
    probe.filename = "";
    probe.buf = head.data();
    probe.buf_size = static_cast<int>(n);
    int score = 0;
    const AVInputFormat* format = av_probe_input_format2(&probe, 1, &score);
    // A guess this weak is FFmpeg taking any text for something (ANSI art).
    if (!format || score < AVPROBE_SCORE_EXTENSION) return {};
    return format->long_name ? format->long_name : format->name;
}

// FFmpeg's own messages (the whitelist's refusal) are not the user's: they are told why in
// words, once. Kept quiet for the call, as it was before.
class QuietFfmpeg {
public:
    QuietFfmpeg() : level_(av_log_get_level()) { av_log_set_level(AV_LOG_QUIET); }
    ~QuietFfmpeg() { av_log_set_level(level_); }
    QuietFfmpeg(const QuietFfmpeg&) = delete;
    QuietFfmpeg& operator=(const QuietFfmpeg&) = delete;

private:
    int level_;
};

struct FormatCloser {
    void operator()(AVFormatContext* c) const { avformat_close_input(&c); }
};
struct CodecCloser {
    void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct PacketCloser {
    void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct FrameCloser {
    void operator()(AVFrame* f) const { av_frame_free(&f); }
};

} // namespace

SoundCheck checkSound(const std::filesystem::path& file) {
    SoundCheck r;
    const QuietFfmpeg quiet;
    AVFormatContext* raw = nullptr;
    // Only the demuxers of sound containers are tried, and only this file is opened: FFmpeg's
    // others (text as ANSI art, pictures, playlists that open other files or addresses) are
    // never asked to make sense of it.
    AVDictionary* options = nullptr;
    av_dict_set(&options, "format_whitelist", "wav,ogg,mp3,flac,aac,mov,mp4,m4a,matroska,webm", 0);
    av_dict_set(&options, "protocol_whitelist", "file", 0);
    // "file:" and the whole path: a relative name with a colon (01:23.wav) is no protocol.
    const std::string url = "file:" + std::filesystem::absolute(file).string();
    const int opened = avformat_open_input(&raw, url.c_str(), nullptr, &options);
    av_dict_free(&options);
    if (opened < 0) {
        const std::string is = whatItIs(file);
        r.problem = is.empty() ? "is not a sound: no sound format reads it (WAV, OGG, Opus, MP3, FLAC, AAC, MP4 or WebM)"
                               : "is not a sound: FFmpeg reads it as " + is + ", not as WAV, OGG, Opus, MP3, FLAC, AAC, MP4 or WebM";
        return r;
    }
    std::unique_ptr<AVFormatContext, FormatCloser> in(raw);
    r.container = in->iformat->name;
    const auto played = playedContainers.find(r.container);
    if (played == playedContainers.end()) {
        r.problem = "is not a sound browsers play (it reads as " + std::string(in->iformat->long_name ? in->iformat->long_name : in->iformat->name) +
                    "; WAV, OGG, Opus, MP3, FLAC, AAC or WebM are)";
        return r;
    }
    r.extension = played->second;
    if (int e = avformat_find_stream_info(in.get(), nullptr); e < 0) {
        r.problem = "is not a sound (" + avText(e) + ")";
        return r;
    }
    const AVCodec* codec = nullptr;
    const int stream = av_find_best_stream(in.get(), AVMEDIA_TYPE_AUDIO, -1, -1, &codec, 0);
    if (stream < 0 || !codec) {
        r.problem = "holds no sound that can be decoded";
        return r;
    }
    r.codec = codec->name;
    std::unique_ptr<AVCodecContext, CodecCloser> decoder(avcodec_alloc_context3(codec));
    if (!decoder || avcodec_parameters_to_context(decoder.get(), in->streams[stream]->codecpar) < 0 || avcodec_open2(decoder.get(), codec, nullptr) < 0) {
        r.problem = "holds sound in " + r.codec + " that cannot be decoded";
        return r;
    }
    std::unique_ptr<AVPacket, PacketCloser> packet(av_packet_alloc());
    std::unique_ptr<AVFrame, FrameCloser> frame(av_frame_alloc());
    // The first frame that decodes says it is sound; a bound on packets read keeps a file of
    // endless undecodable packets from holding the command.
    for (int packets = 0; packets < 500 && av_read_frame(in.get(), packet.get()) >= 0; ++packets) {
        const bool ours = packet->stream_index == stream;
        const bool sent = ours && avcodec_send_packet(decoder.get(), packet.get()) >= 0;
        av_packet_unref(packet.get());
        if (sent && avcodec_receive_frame(decoder.get(), frame.get()) >= 0 && frame->nb_samples > 0) return r;
    }
    avcodec_send_packet(decoder.get(), nullptr);
    if (avcodec_receive_frame(decoder.get(), frame.get()) >= 0 && frame->nb_samples > 0) return r;
    r.problem = "holds no sound that decodes (its " + r.codec + " frames are broken)";
    return r;
}

} // namespace chartoon::player
