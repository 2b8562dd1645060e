#include <chartoon/player/sound_probe.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <memory>
#include <set>

namespace chartoon::player {

namespace {

std::string avText(int err) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(err, buf, sizeof buf);
    return buf;
}

// The containers the web player's browsers play sound from (FFmpeg's demuxer names).
const std::set<std::string> playedContainers = {"wav", "ogg", "mp3", "flac", "aac", "mov,mp4,m4a,3gp,3g2,mj2", "matroska,webm"};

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
    AVFormatContext* raw = nullptr;
    // Only the demuxers of sound containers are tried, and only this file is opened: FFmpeg's
    // others (text as ANSI art, pictures, playlists that open other files or addresses) are
    // never asked to make sense of it.
    AVDictionary* options = nullptr;
    av_dict_set(&options, "format_whitelist", "wav,ogg,mp3,flac,aac,mov,mp4,m4a,matroska,webm", 0);
    av_dict_set(&options, "protocol_whitelist", "file", 0);
    const int opened = avformat_open_input(&raw, file.c_str(), nullptr, &options);
    av_dict_free(&options);
    if (opened < 0) {
        r.problem = "is not a sound (it reads as none of WAV, OGG, Opus, MP3, FLAC, AAC or WebM: " + avText(opened) + ")";
        return r;
    }
    std::unique_ptr<AVFormatContext, FormatCloser> in(raw);
    r.container = in->iformat->name;
    if (!playedContainers.count(r.container)) {
        r.problem = "is not a sound browsers play (it reads as " + std::string(in->iformat->long_name ? in->iformat->long_name : in->iformat->name) +
                    "; WAV, OGG, Opus, MP3, FLAC, AAC or WebM are)";
        return r;
    }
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
