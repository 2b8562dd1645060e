// Where a player's parameter values come from at a time: an animation (interpolated) or a
// movie script (its frame at that time).
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/importer.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/parameter.hpp>

#include <memory>

namespace chartoon {
class Registry;
}

namespace chartoon::player {

class ValueSource {
public:
    virtual ~ValueSource() = default;
    virtual double duration() const = 0;
    // How long one pass lasts when it loops: its duration, and for frames the last one's time
    // on screen too (328 frames at 60 fps loop every 328/60 s, each shown once).
    virtual double loopLength() const { return duration(); }
    // The source's own frame rate (a movie script's, a tracker's), 0 when it has none.
    virtual double nativeFps() const { return 0; }
    // Every parameter of out's profile at time t (neutral where the source says nothing).
    virtual void valuesAt(double t, ParameterValues& out) const = 0;
};

class AnimationSource final : public ValueSource {
public:
    // `fps`: the rate the knots were made at, when the file said (0: none).
    explicit AnimationSource(Animation a, double fps = 0) : animation_(std::move(a)), fps_(fps) {}
    double duration() const override { return animation_.duration(); }
    double nativeFps() const override { return fps_; }
    void valuesAt(double t, ParameterValues& out) const override { animation_.valuesAt(t, out); }

private:
    Animation animation_;
    double fps_;
};

class MovieSource final : public ValueSource {
public:
    explicit MovieSource(MovieScript m) : movie_(std::move(m)) {}
    double duration() const override { return movie_.duration(); }
    double loopLength() const override { return movie_.fps > 0 && !movie_.rows.empty() ? movie_.duration() + 1 / movie_.fps : movie_.duration(); }
    double nativeFps() const override { return movie_.fps; }
    // The script's frame nearest to t: played at another rate, frames repeat or drop.
    void valuesAt(double t, ParameterValues& out) const override;

private:
    MovieScript movie_;
};

// What an importer read, as a source: frames frame by frame, knots interpolated. Channels
// the profile lacks are named in `warnings`.
std::unique_ptr<ValueSource> makeValueSource(ImportedData data, const Profile& profile, const std::string& name,
                                             std::vector<std::string>* warnings = nullptr);

// Any file an importer of the registry reads (docs/architecture.md, "Formats").
std::unique_ptr<ValueSource> openValueSource(const Registry& registry, const std::filesystem::path& file,
                                             const Profile& profile, std::vector<std::string>* warnings = nullptr);

} // namespace chartoon::player
