#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/frame_damage.hpp>
#include <chartoon/mapping/apply_map.hpp>
#include <chartoon/player/scene_player.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/renderer.hpp>

#include <cairo.h>

#include <algorithm>
#include <cmath>

namespace chartoon::player {

namespace {

// A file played on the clock into a face's mixer, owning the parameters it has channels for.
struct Clocked {
    std::unique_ptr<ValueSource> source;
    bool loop = true;
    std::shared_ptr<LiveSource> owner;
    std::vector<std::size_t> parameters;
};

// A hand-made animation over the sources: per channel, the parameter and how it meets them.
struct Overlay {
    Animation animation;
    bool loop = true;
    double duration = 0;
    std::vector<std::size_t> parameters;    // per channel of `animation`; npos: not the face's
    std::vector<mapping::Combine> combines; // per channel
};

double playTime(double t, double duration, bool loop) {
    if (duration <= 0) return 0;
    if (loop) return std::fmod(std::max(0.0, t), duration);
    return std::clamp(t, 0.0, duration);
}


const Profile& noParameters() {
    static const Profile p;
    return p;
}

struct FaceSlot {
    Face face;
    SceneFace placement;
    std::unique_ptr<LiveMixer> mixer;
    std::vector<Clocked> clocked;
    std::vector<Overlay> overlays;
    ParameterValues values{noParameters()}, scratch{noParameters()};
    Pose pose;
    RasterCanvas background{1, 1};
    std::vector<char> cached; // per node: drawn in `background` (staticNodes)
    Affine view;              // drawing → the canvas, at `drawnAt` times the scene's size
    double drawnAt = 1;
    FrameDamage damage;       // what paintChanges has drawn of it on the canvas
    SnapshotInfo info;
    int sources = 0;                                 // made in the mixer so far
    std::vector<std::pair<int, std::size_t>> live;   // mixer source number → input index
    std::vector<LiveClock::time_point> shown;        // per `live`: the newest arrival already shown
    std::vector<std::pair<std::size_t, double>> push;
};

} // namespace

struct ScenePlayer::Impl {
    const Registry& registry;
    Scene scene;
    ScenePlayerOptions options;
    std::vector<std::unique_ptr<FaceSlot>> faces;
    std::vector<std::unique_ptr<LiveInput>> inputs;
    std::vector<std::unique_ptr<LatencySamples>> latency;
    std::map<std::string, std::size_t> inputIndex;
    std::map<std::string, ImportedData> files;
    std::map<std::filesystem::path, mapping::MapFile> maps;
    FrameSignal signal;
    double duration = 0, loopLength = 0;
    // The canvas paintChanges drew into last, at what scale, and what its caller drew over.
    const unsigned char* lastCanvas = nullptr;
    int lastWidth = 0, lastHeight = 0;
    double lastScale = 0;
    PixelRect drawnOver;

    Impl(const Registry& r, Scene s, ScenePlayerOptions o) : registry(r), scene(std::move(s)), options(std::move(o)) {}

    // Runs f; what it throws is said again at the scene's line that named the file.
    template <class F>
    auto at(int line, const std::string& what, F&& f) -> decltype(f()) {
        try {
            return f();
        } catch (const Error& e) {
            throw Error(what + ": " + e.what(), scene.file, line);
        }
    }

    const mapping::MapFile& map(const std::filesystem::path& p, Diagnostics* warnings) {
        auto it = maps.find(p);
        if (it == maps.end()) it = maps.emplace(p, mapping::loadMap(p, warnings)).first;
        return it->second;
    }

    const ImportedData& file(const SceneInput& in, Diagnostics* warnings) {
        auto it = files.find(in.id);
        if (it != files.end()) return it->second;
        auto o = options.inputFiles.find(in.id);
        const std::filesystem::path path = o != options.inputFiles.end() ? std::filesystem::path(o->second) : scene.resolve(in.file);
        return files.emplace(in.id, registry.importFile(path, warnings)).first->second;
    }

    LiveInput& liveInput(const SceneInput& in) {
        if (auto it = inputIndex.find(in.id); it != inputIndex.end()) return *inputs[it->second];
        const LiveSourceType* type = registry.liveSourceFor(in.protocol);
        if (!type) {
            std::string known;
            for (const auto* t : registry.liveSourceTypes()) known += (known.empty() ? "" : ", ") + t->protocol;
            throw Error("input '" + in.id + "': no live source speaks protocol '" + in.protocol + "' (loaded: " +
                            (known.empty() ? std::string("none") : known) + ")",
                        scene.file, in.line);
        }
        auto o = options.inputEndpoints.find(in.id);
        Endpoint e = parseEndpoint(o != options.inputEndpoints.end() ? o->second : in.listen, type->defaultPort);
        // --listen for a scene gives the address every input listens on (its port is the input's).
        if (!options.listenHost.empty()) e.host = parseEndpoint(options.listenHost, 0).host;
        // Two inputs on one port: said with both names, not as the socket's "address in use".
        for (const auto& other : inputs) {
            const Endpoint& b = other->bound();
            if (e.port != 0 && b.port == e.port && b.transport == e.transport && (b.host == e.host || b.host == "0.0.0.0" || e.host == "0.0.0.0"))
                throw Error("input '" + in.id + "' would listen on " + e.text() + ", where input '" + other->name() + "' listens", scene.file, in.line);
        }
        inputIndex.emplace(in.id, inputs.size());
        inputs.push_back(std::make_unique<LiveInput>(in.id, *type, e, options.live));
        latency.push_back(std::make_unique<LatencySamples>());
        return *inputs.back();
    }

    void load(Diagnostics* warnings) {
        for (const auto& sf : scene.faces) {
            auto slot = std::make_unique<FaceSlot>();
            slot->placement = sf;
            slot->face = at(sf.line, "face '" + sf.id + "'", [&] { return loadFace(scene.resolve(sf.file), registry, warnings); });
            FaceSlot& f = *slot;
            const Profile& profile = f.face.profile;
            f.mixer = std::make_unique<LiveMixer>(profile);
            f.mixer->setSignal(&signal);
            f.values = ParameterValues(profile);
            f.scratch = ParameterValues(profile);
            for (const auto& src : sf.sources) {
                const SceneInput& in = *scene.input(src.input);
                const bool fileOverride = options.inputFiles.count(in.id) > 0;
                const mapping::MapFile* m =
                    src.map.empty() ? nullptr : &at(src.line, "face '" + sf.id + "'", [&]() -> const mapping::MapFile& { return map(scene.resolve(src.map), warnings); });
                if (m && warnings) warnIfForAnother(*m, sf, profile, src.line, warnings);
                const std::string name = sf.id + " <- " + in.id;
                if (in.live() && !fileOverride) {
                    LiveTarget t;
                    t.name = name;
                    t.mixer = f.mixer.get();
                    t.profile = &profile;
                    if (m) t.map = *m;
                    t.subject = src.subject;
                    t.hold = options.hold >= -1 ? options.hold : in.hold;
                    t.fade = in.fade;
                    LiveInput& li = liveInput(in);
                    li.addTarget(std::move(t));
                    f.live.emplace_back(f.sources++, inputIndex[in.id]);
                    continue;
                }
                const ImportedData& data = at(in.line, "input '" + in.id + "'", [&]() -> const ImportedData& { return file(in, warnings); });
                ImportedData mapped = m ? mapping::applyMap(*m, data, profile, nullptr, warnings, options.auScale) : data;
                Clocked c;
                c.loop = in.loop;
                for (const auto& ch : mapped.channelNames())
                    if (auto i = profile.indexOf(ch)) c.parameters.push_back(*i);
                std::vector<std::string> unknown;
                c.source = makeValueSource(std::move(mapped), profile, name, &unknown);
                if (warnings)
                    for (const auto& u : unknown) warnings->warn(Error(u + (m ? "" : " (give the source a map)"), scene.file, src.line));
                c.owner = f.mixer->addSource(name);
                ++f.sources;
                for (auto refused : c.owner->claimIndices(c.parameters))
                    if (warnings) warnings->warn(Error(name + ": parameter '" + profile[refused].id + "' is driven by an earlier source", scene.file, src.line));
                c.parameters = c.owner->owned();
                duration = std::max(duration, c.source->duration());
                loopLength = std::max(loopLength, c.loop ? c.source->loopLength() : c.source->duration());
                f.clocked.push_back(std::move(c));
            }
            for (const auto& a : sf.animations) {
                Overlay o;
                o.animation = at(a.line, "face '" + sf.id + "'", [&] { return registry.importFile(scene.resolve(a.file), warnings).toAnimation(); });
                o.loop = a.loop;
                o.duration = o.animation.duration();
                duration = std::max(duration, o.duration);
                loopLength = std::max(loopLength, o.duration);
                for (const auto& ch : o.animation.channels) {
                    auto i = profile.indexOf(ch.parameter);
                    if (!i && warnings) warnings->warn(Error("the face has no parameter '" + ch.parameter + "'", scene.resolve(a.file).string()));
                    o.parameters.push_back(i ? *i : std::string::npos);
                    mapping::Combine mode = mapping::Combine::Replace;
                    for (const auto& src : sf.sources) {
                        if (src.map.empty()) continue;
                        const auto& m = map(scene.resolve(src.map), warnings);
                        if (const auto* e = m.find(ch.parameter)) {
                            mode = e->combine.value_or(m.combine);
                            break;
                        }
                    }
                    o.combines.push_back(mode);
                }
                f.overlays.push_back(std::move(o));
            }
            f.shown.assign(f.live.size(), LiveClock::time_point{});
            prepareDrawing(f);
            faces.push_back(std::move(slot));
        }
    }

    // A map made for another face leaves out what that face has and this one lacks: said once.
    void warnIfForAnother(const mapping::MapFile& m, const SceneFace& sf, const Profile& profile, int line, Diagnostics* warnings) {
        std::size_t missing = 0;
        for (const auto& e : m.entries) missing += profile.find(e.parameter) ? 0 : 1;
        if (missing == 0) return;
        std::error_code ec;
        const bool other = !m.face.empty() && std::filesystem::weakly_canonical(m.facePath(), ec) != std::filesystem::weakly_canonical(scene.resolve(sf.file), ec);
        warnings->warn(Error("face '" + sf.id + "': " + std::to_string(missing) + " of the " + std::to_string(m.entries.size()) + " entries of " + m.file +
                                 " name parameters the face lacks" + (other ? " (the map was made for " + m.facePath().lexically_normal().string() + ")" : ""),
                             scene.file, line));
    }

    // The face as drawn on a canvas `scale` times the scene's size: placed on whole pixels, so
    // its cached background is laid down as it is, never resampled, and drawn at the size it
    // is shown (a window's letterbox).
    void prepareDrawing(FaceSlot& f, double scale = 1) {
        const auto& p = f.placement;
        const double k = p.scale * scale;
        f.view = Affine::translation(std::round(p.x * scale), std::round(p.y * scale)) * Affine::scaling(k, k);
        f.drawnAt = scale;
        const int w = std::max(1, static_cast<int>(std::ceil(f.face.width * k)));
        const int h = std::max(1, static_cast<int>(std::ceil(f.face.height * k)));
        f.background = RasterCanvas(w, h);
        // What never moves is drawn once: the background layers and the foreground below
        // every animated component.
        f.cached = staticNodes(f.face);
        ParameterValues neutral(f.face.profile);
        f.background.clear(p.transparent ? std::nullopt : f.face.background);
        cairo_t* cr = cairo_create(f.background.surface());
        {
            CairoRenderer r(cr);
            r.transform(Affine::scaling(k, k));
            drawPoseNodes(r, chartoon::pose(f.face, neutral), f.cached, true);
        }
        cairo_destroy(cr);
        cairo_surface_flush(f.background.surface());
    }

    void scaleTo(double scale) {
        for (auto& f : faces)
            if (f->drawnAt != scale) prepareDrawing(*f, scale);
    }

    void update(double t, LiveClock::time_point now, bool posed) {
        for (auto& slot : faces) {
            FaceSlot& f = *slot;
            for (auto& c : f.clocked) {
                c.source->valuesAt(playTime(t, c.loop ? c.source->loopLength() : c.source->duration(), c.loop), f.scratch);
                f.push.clear();
                for (auto p : c.parameters) f.push.emplace_back(p, f.scratch.at(p));
                if (!f.push.empty()) c.owner->push(f.push, LiveClock::time_point{});
            }
            f.mixer->snapshot(f.values, now, &f.info);
            const Profile& profile = f.face.profile;
            for (const auto& o : f.overlays) {
                const double at = playTime(t, o.duration, o.loop);
                for (std::size_t c = 0; c < o.animation.channels.size(); ++c) {
                    const auto p = o.parameters[c];
                    if (p == std::string::npos) continue;
                    const double neutral = profile[p].neutral;
                    const double a = o.animation.channels[c].valueAt(at, neutral);
                    f.values.setAt(p, profile[p].clamp(mapping::combineValues(o.combines[c], f.values.at(p), a, neutral)));
                }
            }
            if (posed) chartoon::poseInto(f.face, f.values, f.pose, false, true);
        }
    }

    void paint(RasterCanvas& canvas, double scale) {
        forget();
        scaleTo(scale);
        draw(canvas, nullptr);
    }

    void forget() {
        for (auto& f : faces) f->damage.reset();
        lastCanvas = nullptr;
        drawnOver = {};
    }

    PixelRect paintChanges(RasterCanvas& canvas, double scale) {
        const int w = canvas.width(), h = canvas.height();
        const bool same = canvas.data() == lastCanvas && w == lastWidth && h == lastHeight && scale == lastScale;
        if (!same) forget();
        scaleTo(scale);
        PixelRect r = drawnOver;
        for (auto& slot : faces) r.include(slot->damage.update(slot->pose, slot->cached, slot->view, w, h));
        // Faces overlap: what one face's damage reaches of another's components is drawn whole too.
        for (bool grew = true; grew;) {
            grew = false;
            for (auto& slot : faces) grew = slot->damage.growToWhole(r) || grew;
        }
        lastCanvas = canvas.data();
        lastWidth = w;
        lastHeight = h;
        lastScale = scale;
        drawnOver = {};
        if (!same) r = {0, 0, w, h};
        r = r.clippedTo(w, h);
        if (!r.empty()) draw(canvas, &r);
        return r;
    }

    // The whole frame, or only `within` it: there the scene's background, each face's cached
    // background, and those of its components that reach into it (the rest is on the canvas).
    // Those lie wholly inside (growToWhole), so no clip is needed: each is drawn as a whole
    // redraw draws it.
    void draw(RasterCanvas& canvas, const PixelRect* within) const {
        cairo_t* cr = cairo_create(canvas.surface());
        auto area = [&] {
            if (within) cairo_rectangle(cr, within->x0, within->y0, within->x1 - within->x0, within->y1 - within->y0);
            else cairo_rectangle(cr, 0, 0, canvas.width(), canvas.height());
        };
        cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
        if (scene.background) {
            const Colour c = *scene.background;
            cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
        } else {
            cairo_set_source_rgba(cr, 0, 0, 0, 0);
        }
        area();
        cairo_fill(cr);
        cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
        for (const SceneFace* sf : scene.drawingOrder()) {
            const FaceSlot& f = *faces[static_cast<std::size_t>(sf - scene.faces.data())];
            cairo_set_source_surface(cr, f.background.surface(), f.view.e, f.view.f);
            area();
            cairo_fill(cr);
            cairo_save(cr);
            {
                CairoRenderer r(cr);
                r.transform(f.view);
                if (!within) {
                    drawPoseNodes(r, f.pose, f.cached, false);
                } else {
                    for (std::size_t i = 0; i < f.pose.components.size(); ++i)
                        if (f.damage.pixels(i).intersects(*within)) drawComponent(r, f.pose.components[i]);
                }
            }
            cairo_restore(cr);
        }
        cairo_destroy(cr);
        cairo_surface_flush(canvas.surface());
    }

    void presented(LiveClock::time_point when) {
        for (auto& slot : faces) {
            FaceSlot& f = *slot;
            for (std::size_t k = 0; k < f.live.size(); ++k) {
                const auto number = static_cast<std::size_t>(f.live[k].first);
                if (number >= f.info.arrivals.size()) continue;
                const auto arrival = f.info.arrivals[number];
                if (arrival == LiveClock::time_point{} || arrival <= f.shown[k]) continue;
                f.shown[k] = arrival;
                latency[f.live[k].second]->add(std::chrono::duration<double>(when - arrival).count());
            }
        }
    }
};

ScenePlayer::ScenePlayer(const Registry& registry, Scene scene, ScenePlayerOptions options, Diagnostics* warnings)
    : impl_(std::make_unique<Impl>(registry, std::move(scene), std::move(options))) {
    impl_->load(warnings);
}

ScenePlayer::~ScenePlayer() { stop(); }

void ScenePlayer::start() {
    try {
        for (auto& i : impl_->inputs) i->start();
    } catch (...) {
        stop();
        throw;
    }
}

void ScenePlayer::stop() {
    if (!impl_) return;
    for (auto& i : impl_->inputs) i->stop();
}

const Scene& ScenePlayer::scene() const { return impl_->scene; }
double ScenePlayer::duration() const { return impl_->duration; }
double ScenePlayer::loopLength() const { return impl_->loopLength; }
bool ScenePlayer::hasLiveInputs() const { return !impl_->inputs.empty(); }
FrameSignal& ScenePlayer::signal() { return impl_->signal; }
void ScenePlayer::update(double t, LiveClock::time_point now, bool posed) { impl_->update(t, now, posed); }
void ScenePlayer::paint(RasterCanvas& canvas) { impl_->paint(canvas, 1); }
void ScenePlayer::paint(RasterCanvas& canvas, double scale) { impl_->paint(canvas, scale); }
PixelRect ScenePlayer::paintChanges(RasterCanvas& canvas, double scale) { return impl_->paintChanges(canvas, scale); }
void ScenePlayer::drawnOver(const PixelRect& pixels) { impl_->drawnOver.include(pixels); }
void ScenePlayer::drawnOver() { impl_->forget(); }
void ScenePlayer::presented(LiveClock::time_point when) { impl_->presented(when); }
void ScenePlayer::show(std::size_t i, const ParameterValues& values) {
    FaceSlot& f = *impl_->faces.at(i);
    for (std::size_t k = 0; k < f.values.size() && k < values.size(); ++k) f.values.setAt(k, values.at(k));
    chartoon::poseInto(f.face, f.values, f.pose, false, true);
}

std::size_t ScenePlayer::faces() const { return impl_->faces.size(); }
const Face& ScenePlayer::face(std::size_t i) const { return impl_->faces.at(i)->face; }
const SceneFace& ScenePlayer::placement(std::size_t i) const { return impl_->faces.at(i)->placement; }
const ParameterValues& ScenePlayer::values(std::size_t i) const { return impl_->faces.at(i)->values; }

std::vector<InputView> ScenePlayer::inputs() const {
    std::vector<InputView> out;
    for (std::size_t i = 0; i < impl_->inputs.size(); ++i) out.push_back({impl_->inputs[i].get(), impl_->latency[i].get()});
    return out;
}

Scene singleFaceScene(const Face& face, const std::filesystem::path& file, int width, int height) {
    Scene s;
    // What the window's title and messages call it: the face, not "a scene".
    s.name = !face.name.empty() ? face.name : file.stem().string();
    s.width = width;
    s.height = height;
    s.background = face.background ? face.background : std::optional<Colour>(Colour{255, 255, 255, 255});
    SceneFace f;
    f.id = face.name.empty() ? "face" : face.name;
    f.file = std::filesystem::absolute(file);
    f.scale = std::min(width / face.width, height / face.height);
    f.x = (width - face.width * f.scale) / 2;
    f.y = (height - face.height * f.scale) / 2;
    s.faces.push_back(std::move(f));
    return s;
}

} // namespace chartoon::player
