#include "web_player.hpp"

#include <chartoon/animation_file.hpp>
#include <chartoon/builtin_plugins.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace chartoon::web {
namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();

std::string lines(const std::vector<Error>& list) {
    std::string out;
    for (const auto& e : list) out += std::string(e.what()) + "\n";
    return out;
}

} // namespace

// Binds a live frame's channels to the face's parameters by name once per layout, then copies
// each frame's values (NaN: the channel keeps its last value).
class WebPlayer::LiveSink final : public LiveFrameSink {
public:
    explicit LiveSink(WebPlayer& p) : player_(p) {}
    void frame(const LiveFrame& f) override {
        if (!player_.face_) return;
        if (f.layout != layout_ || !bound_) {
            const Profile& profile = player_.face_->profile;
            index_.assign(f.channels->size(), -1);
            for (std::size_t c = 0; c < f.channels->size(); ++c)
                if (auto i = profile.indexOf((*f.channels)[c])) index_[c] = static_cast<int>(*i);
            layout_ = f.layout;
            bound_ = true;
        }
        for (std::size_t c = 0; c < f.values.size() && c < index_.size(); ++c)
            if (index_[c] >= 0 && !std::isnan(f.values[c])) player_.live_[static_cast<std::size_t>(index_[c])] = f.values[c];
        ++player_.liveFrames_;
    }
    void unbind() { bound_ = false; }

private:
    WebPlayer& player_;
    std::vector<int> index_;
    std::uint64_t layout_ = 0;
    bool bound_ = false;
};

WebPlayer::WebPlayer() { loadBuiltinPlugins(registry_); }
WebPlayer::~WebPlayer() = default;

std::string WebPlayer::loadFace(const std::string& path) {
    try {
        Diagnostics d;
        auto face = std::make_unique<Face>(chartoon::loadFace(path, registry_, &d));
        warnings_ = lines(d.warnings());
        // The motion stays: what it says of parameters this face lacks is not drawn.
        face_ = std::move(face);
        values_ = std::make_unique<ParameterValues>(face_->profile);
        held_.assign(face_->profile.size(), std::nullopt);
        live_.assign(face_->profile.size(), nan);
        if (sink_) sink_->unbind();
        pose_ = Pose{};
        commands_ = CanvasCommands{};
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::string WebPlayer::loadMotion(const std::string& path) {
    if (!face_) return path + ": load a face first";
    try {
        Diagnostics d;
        const auto ext = std::filesystem::path(path).extension();
        if (ext != ".ctanim" && ext != ".ctmovie")
            return path + ": the web player plays animations (.ctanim) and movie scripts (.ctmovie); `chartoon export-web` turns the other files CharToon reads into one of them";
        if (ext == ".ctanim") {
            Animation a = loadAnimationFile(path, &d).animation;
            movie_.reset();
            animation_ = std::move(a);
        } else {
            MovieReadOptions o;
            o.profile = &face_->profile;
            o.keepUnknownColumns = true; // for a face loaded after it
            MovieReadReport report;
            MovieScript m = loadMovieScript(path, o, &report);
            animation_.reset();
            movie_ = std::move(m);
            for (const auto& c : report.unknownColumns)
                d.warn(Error("column '" + c + "' is not a parameter of the face; ignored", path));
        }
        warnings_ = lines(d.warnings());
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

void WebPlayer::clearMotion() {
    animation_.reset();
    movie_.reset();
}

double WebPlayer::faceWidth() const { return face_ ? face_->width : 0; }
double WebPlayer::faceHeight() const { return face_ ? face_->height : 0; }
double WebPlayer::duration() const { return animation_ ? animation_->duration() : movie_ ? movie_->duration() : 0; }
double WebPlayer::motionFps() const { return movie_ ? movie_->fps : 0; }

int WebPlayer::parameterCount() const { return face_ ? static_cast<int>(face_->profile.size()) : 0; }

static const Parameter* parameterAt(const Face* f, int i) {
    if (!f || i < 0 || static_cast<std::size_t>(i) >= f->profile.size()) return nullptr;
    return &f->profile[static_cast<std::size_t>(i)];
}
std::string WebPlayer::parameterId(int i) const {
    const Parameter* p = parameterAt(face_.get(), i);
    return p ? p->id : std::string();
}
double WebPlayer::parameterMin(int i) const {
    const Parameter* p = parameterAt(face_.get(), i);
    return p ? p->min : nan;
}
double WebPlayer::parameterMax(int i) const {
    const Parameter* p = parameterAt(face_.get(), i);
    return p ? p->max : nan;
}
double WebPlayer::parameterNeutral(int i) const {
    const Parameter* p = parameterAt(face_.get(), i);
    return p ? p->neutral : nan;
}

std::string WebPlayer::set(const std::string& id, double v) {
    if (!face_) return "no face is loaded";
    const auto i = face_->profile.indexOf(id);
    if (!i) return "the face has no parameter '" + id + "'";
    if (!std::isfinite(v)) return "'" + id + "' is set to a number, not " + std::to_string(v);
    held_[*i] = v;
    return "";
}

void WebPlayer::unset(const std::string& id) {
    if (!face_) return;
    if (const auto i = face_->profile.indexOf(id)) held_[*i].reset();
}

void WebPlayer::unsetAll() { held_.assign(held_.size(), std::nullopt); }

double WebPlayer::value(const std::string& id) const {
    if (!face_) return nan;
    const auto i = face_->profile.indexOf(id);
    return i ? face_->profile[*i].clamp(values_->at(*i)) : nan;
}

void WebPlayer::liveStart() {
    const LiveSourceType* t = registry_.liveSourceFor("ascii");
    decoder_ = t ? t->createDecoder() : nullptr;
    sink_ = std::make_unique<LiveSink>(*this);
    live_.assign(live_.size(), nan);
    liveFrames_ = liveRefused_ = 0;
}

int WebPlayer::liveReceive(const std::string& text) {
    problem_.clear();
    if (!decoder_) {
        problem_ = "live mode is not started";
        return 2;
    }
    // A WebSocket message may hold several lines; the decoder reads one line at a time. A
    // line refused is counted and the next ones are still read.
    int result = 1;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const auto* bytes = reinterpret_cast<const unsigned char*>(text.data()) + start;
        std::string why;
        const LiveDecode d = decoder_->decode({bytes, end - start}, *sink_, &why);
        if (d == LiveDecode::Malformed || d == LiveDecode::Truncated) {
            ++liveRefused_;
            problem_ = why;
            result = std::max(result, d == LiveDecode::Malformed ? 2 : 3);
        } else if (d == LiveDecode::Frames && result == 1) {
            result = 0;
        }
        start = end + 1;
    }
    return result;
}

void WebPlayer::liveStop() {
    decoder_.reset();
    live_.assign(live_.size(), nan);
}

void WebPlayer::valuesAt(double t) {
    // As the desktop player reads them: an animation interpolated at t, a movie script's
    // nearest frame (chartoon::player::MovieSource).
    if (animation_) animation_->valuesAt(t, *values_);
    else if (movie_ && movie_->frames() > 0) movie_->valuesAt(movie_->frameAt(t), *values_);
    else values_->resetToNeutral();
    for (std::size_t i = 0; i < live_.size(); ++i)
        if (!std::isnan(live_[i])) values_->setAt(i, live_[i]);
    for (std::size_t i = 0; i < held_.size(); ++i)
        if (held_[i]) values_->setAt(i, *held_[i]);
}

void WebPlayer::draw(double t, int width, int height) {
    commands_.reset();
    if (!face_ || width <= 0 || height <= 0) return;
    valuesAt(t);
    poseInto(*face_, *values_, pose_);
    commands_.clear(face_->background.value_or(Colour{0, 0, 0, 0}), !face_->background);
    commands_.save();
    commands_.transform(fitTransform(face_->width, face_->height, width, height));
    drawPose(commands_, pose_);
    commands_.restore();
}

} // namespace chartoon::web
