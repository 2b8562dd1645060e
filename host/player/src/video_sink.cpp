#include "audio_track.hpp"

#include <chartoon/error.hpp>
#include <chartoon/output_file.hpp>
#include <chartoon/player/video_sink.hpp>

extern "C" {
#include <libavfilter/avfilter.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstring>

#include <cmath>
#include <random>

namespace chartoon::player {

namespace {

struct Target {
    const char* container;
    const char* codec;
    AVPixelFormat pixels;
    const char* audioCodec; // nullptr: no sound in this container
};

Target targetFor(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".mp4") return {"mp4", "libx264", AV_PIX_FMT_YUV420P, "aac"};
    if (ext == ".webm") return {"webm", "libvpx-vp9", AV_PIX_FMT_YUV420P, "libopus"};
    // GIF frames get a palette of their own from FFmpeg's palettegen and paletteuse filters.
    if (ext == ".gif") return {"gif", "gif", AV_PIX_FMT_PAL8, nullptr};
    throw Error("videos are .mp4, .webm or .gif, not '" + ext + "'", file.string());
}

} // namespace

bool isVideoFile(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".mp4" || ext == ".webm" || ext == ".gif";
}

struct VideoSink::Impl {
    std::unique_ptr<OutputFile> out; // first, so destroyed last: after the file is closed
    Target target{};
    AVFormatContext* fmt = nullptr;
    AVCodecContext* enc = nullptr;
    AVStream* stream = nullptr;
    SwsContext* sws = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* pkt = nullptr;
    std::unique_ptr<AudioTrack> audio;
    FrameFormat format;
    bool headerWritten = false, finished = false;
    AVFilterGraph* graph = nullptr; // GIF: BGRA frames in, paletted frames out
    AVFilterContext* graphIn = nullptr;
    AVFilterContext* graphOut = nullptr;

    ~Impl() {
        avfilter_graph_free(&graph);
        if (fmt && headerWritten && !finished) av_write_trailer(fmt);
        sws_freeContext(sws);
        av_frame_free(&frame);
        av_packet_free(&pkt);
        audio.reset();
        avcodec_free_context(&enc);
        if (fmt) {
            if (fmt->pb) avio_closep(&fmt->pb);
            avformat_free_context(fmt);
        }
    }

    void buildPaletteGraph(const std::string& file) {
        graph = avfilter_graph_alloc();
        char args[256];
        std::snprintf(args, sizeof args, "video_size=%dx%d:pix_fmt=%d:time_base=%d/%d:pixel_aspect=1/1", format.width, format.height,
                      AV_PIX_FMT_BGRA, enc->time_base.num, enc->time_base.den);
        if (avfilter_graph_create_filter(&graphIn, avfilter_get_by_name("buffer"), "in", args, nullptr, graph) < 0 ||
            avfilter_graph_create_filter(&graphOut, avfilter_get_by_name("buffersink"), "out", nullptr, nullptr, graph) < 0)
            throw Error("cannot set up the GIF palette filters", file);
        AVFilterInOut* outputs = avfilter_inout_alloc();
        AVFilterInOut* inputs = avfilter_inout_alloc();
        outputs->name = av_strdup("in");
        outputs->filter_ctx = graphIn;
        inputs->name = av_strdup("out");
        inputs->filter_ctx = graphOut;
        const char* chain = "split[a][b];[b]palettegen=stats_mode=single:reserve_transparent=0[p];[a][p]paletteuse=new=1";
        int e = avfilter_graph_parse_ptr(graph, chain, &inputs, &outputs, nullptr);
        avfilter_inout_free(&inputs);
        avfilter_inout_free(&outputs);
        if (e < 0 || (e = avfilter_graph_config(graph, nullptr)) < 0) throwAv(e, "cannot set up the GIF palette filters", file);
    }

    // Paletted frames that the filters have ready go to the encoder.
    void pullPaletted(const std::string& file) {
        AVFrame* paletted = av_frame_alloc();
        while (av_buffersink_get_frame(graphOut, paletted) >= 0) {
            if (int e = avcodec_send_frame(enc, paletted); e < 0) throwAv(e, "cannot encode a GIF frame", file);
            av_frame_unref(paletted);
            drain(false, file);
        }
        av_frame_free(&paletted);
    }

    void drain(bool flush, const std::string& file) {
        if (flush) avcodec_send_frame(enc, nullptr);
        while (avcodec_receive_packet(enc, pkt) >= 0) {
            av_packet_rescale_ts(pkt, enc->time_base, stream->time_base);
            pkt->stream_index = stream->index;
            if (int e = av_interleaved_write_frame(fmt, pkt); e < 0) throwAv(e, "cannot write the video", file);
        }
    }
};

VideoSink::VideoSink(std::filesystem::path file, VideoOptions options) : file_(std::move(file)), options_(std::move(options)) {
    // The encoders' own progress chatter is not for our users; errors still come through.
    av_log_set_level(AV_LOG_ERROR);
    Target t = targetFor(file_);
    if (!options_.audio.empty() && !t.audioCodec) throw Error("a GIF has no sound; use .mp4 or .webm with --audio", file_.string());
}

VideoSink::~VideoSink() = default;

void VideoSink::begin(const FrameFormat& f) {
    impl_ = std::make_unique<Impl>();
    Impl& v = *impl_;
    v.format = f;
    v.target = targetFor(file_);
    const std::string name = file_.string();
    if (std::string(v.target.container) == "gif" && f.fps > 100)
        throw Error("a GIF shows each frame for a whole number of hundredths of a second, so at most 100 fps; use --fps 50 "
                    "or a video (.mp4, .webm)",
                    name);
    v.out = std::make_unique<OutputFile>(file_, file_.extension().string());
    // By container name, not by the temporary's extension, which devices (/dev/null) lack.
    if (int e = avformat_alloc_output_context2(&v.fmt, nullptr, v.target.container, v.out->path().c_str()); e < 0 || !v.fmt)
        throwAv(e, "cannot make a " + std::string(v.target.container) + " file", name);
    const AVCodec* codec = avcodec_find_encoder_by_name(v.target.codec);
    if (!codec) throw Error(std::string("this FFmpeg has no ") + v.target.codec + " encoder", name);
    v.stream = avformat_new_stream(v.fmt, nullptr);
    v.enc = avcodec_alloc_context3(codec);
    // H.264 and VP9 in 4:2:0 need even sizes: an odd one is rounded up.
    const bool even = v.target.pixels == AV_PIX_FMT_YUV420P;
    v.enc->width = even ? (f.width + 1) / 2 * 2 : f.width;
    v.enc->height = even ? (f.height + 1) / 2 * 2 : f.height;
    AVRational rate = av_d2q(f.fps, 100000);
    v.enc->time_base = av_inv_q(rate);
    v.enc->framerate = rate;
    v.enc->pix_fmt = v.target.pixels;
    v.enc->gop_size = static_cast<int>(std::lround(f.fps * 2));
    if (v.fmt->oformat->flags & AVFMT_GLOBALHEADER) v.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary* opts = nullptr;
    const std::string crf = std::to_string(options_.quality);
    if (std::string(v.target.codec) == "libx264") {
        av_dict_set(&opts, "preset", "veryfast", 0);
        av_dict_set(&opts, "crf", crf.c_str(), 0);
    } else if (std::string(v.target.codec) == "libvpx-vp9") {
        av_dict_set(&opts, "deadline", "realtime", 0);
        av_dict_set(&opts, "cpu-used", "8", 0);
        av_dict_set(&opts, "row-mt", "1", 0);
        av_dict_set(&opts, "crf", std::to_string(options_.quality + 10).c_str(), 0);
        v.enc->bit_rate = 0;
    }
    int e = avcodec_open2(v.enc, codec, &opts);
    av_dict_free(&opts);
    if (e < 0) throwAv(e, std::string("cannot start the ") + v.target.codec + " encoder", name);
    avcodec_parameters_from_context(v.stream->codecpar, v.enc);
    v.stream->time_base = v.enc->time_base;
    v.stream->avg_frame_rate = rate;
    if (!options_.audio.empty()) {
        v.audio = std::make_unique<AudioTrack>(options_.audio, v.fmt, v.target.audioCodec);
        v.audio->openEncoder(v.fmt);
    }
    if (e = avio_open(&v.fmt->pb, v.out->path().c_str(), AVIO_FLAG_WRITE); e < 0) throwAv(e, "cannot write the video", name);
    if (e = avformat_write_header(v.fmt, nullptr); e < 0) throwAv(e, "cannot write the video", name);
    v.headerWritten = true;
    v.pkt = av_packet_alloc();
    v.frame = av_frame_alloc();
    if (v.target.pixels == AV_PIX_FMT_PAL8) {
        v.buildPaletteGraph(name);
        return;
    }
    v.frame->format = v.enc->pix_fmt;
    v.frame->width = v.enc->width;
    v.frame->height = v.enc->height;
    av_frame_get_buffer(v.frame, 0);
    // Cairo's ARGB32 is BGRA in memory on little-endian machines.
    v.sws = sws_getContext(f.width, f.height, AV_PIX_FMT_BGRA, v.enc->width, v.enc->height, v.enc->pix_fmt,
                           SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (!v.sws) throw Error("cannot convert frames for the video", name);
}

void VideoSink::write(std::size_t index, const RasterCanvas* pixels, const std::string*) {
    Impl& v = *impl_;
    if (!pixels) return;
    if (v.graph) {
        // The canvas is reused for the next frame, so the filters get a copy.
        AVFrame* in = av_frame_alloc();
        in->format = AV_PIX_FMT_BGRA;
        in->width = pixels->width();
        in->height = pixels->height();
        av_frame_get_buffer(in, 0);
        for (int y = 0; y < in->height; ++y)
            std::memcpy(in->data[0] + static_cast<std::ptrdiff_t>(y) * in->linesize[0],
                        pixels->data() + static_cast<std::ptrdiff_t>(y) * pixels->stride(), static_cast<std::size_t>(in->width) * 4);
        in->pts = static_cast<std::int64_t>(index);
        int e = av_buffersrc_add_frame(v.graphIn, in);
        av_frame_free(&in);
        if (e < 0) throwAv(e, "cannot filter GIF frame " + std::to_string(index), file_.string());
        v.pullPaletted(file_.string());
        return;
    }
    av_frame_make_writable(v.frame);
    const uint8_t* src[1] = {pixels->data()};
    const int stride[1] = {pixels->stride()};
    sws_scale(v.sws, src, stride, 0, pixels->height(), v.frame->data, v.frame->linesize);
    v.frame->pts = static_cast<std::int64_t>(index);
    if (int e = avcodec_send_frame(v.enc, v.frame); e < 0) throwAv(e, "cannot encode frame " + std::to_string(index), file_.string());
    v.drain(false, file_.string());
    if (v.audio) v.audio->writeUntil(static_cast<double>(index + 1) / v.format.fps);
}

void VideoSink::finish() {
    Impl& v = *impl_;
    if (v.graph) {
        if (int e = av_buffersrc_add_frame(v.graphIn, nullptr); e < 0) throwAv(e, "cannot finish the GIF", file_.string());
        v.pullPaletted(file_.string());
    }
    v.drain(true, file_.string());
    if (v.audio) v.audio->finish(static_cast<double>(v.format.frames) / v.format.fps);
    if (int e = av_write_trailer(v.fmt); e < 0) throwAv(e, "cannot finish the video", file_.string());
    avio_closep(&v.fmt->pb);
    v.out->commit();
    v.finished = true;
}

VideoInfo probeVideo(const std::filesystem::path& file) {
    AVFormatContext* in = nullptr;
    if (int e = avformat_open_input(&in, file.c_str(), nullptr, nullptr); e < 0) throwAv(e, "cannot read the video", file.string());
    VideoInfo info;
    avformat_find_stream_info(in, nullptr);
    info.container = in->iformat->name;
    info.duration = in->duration > 0 ? static_cast<double>(in->duration) / AV_TIME_BASE : 0;
    int video = av_find_best_stream(in, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    int audio = av_find_best_stream(in, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
    if (video >= 0) {
        AVStream* s = in->streams[video];
        info.videoCodec = avcodec_get_name(s->codecpar->codec_id);
        info.width = s->codecpar->width;
        info.height = s->codecpar->height;
        info.fps = av_q2d(s->avg_frame_rate.num ? s->avg_frame_rate : s->r_frame_rate);
    }
    if (audio >= 0) {
        AVStream* s = in->streams[audio];
        info.audioCodec = avcodec_get_name(s->codecpar->codec_id);
        if (s->duration > 0) info.audioDuration = static_cast<double>(s->duration) * av_q2d(s->time_base);
    }
    AVPacket* pkt = av_packet_alloc();
    double audioEnd = 0;
    while (av_read_frame(in, pkt) >= 0) {
        if (pkt->stream_index == video) ++info.frames;
        if (pkt->stream_index == audio && pkt->pts != AV_NOPTS_VALUE)
            audioEnd = std::max(audioEnd, static_cast<double>(pkt->pts + pkt->duration) * av_q2d(in->streams[audio]->time_base));
        av_packet_unref(pkt);
    }
    if (audio >= 0 && info.audioDuration == 0) info.audioDuration = audioEnd;
    av_packet_free(&pkt);
    avformat_close_input(&in);
    return info;
}

} // namespace chartoon::player
