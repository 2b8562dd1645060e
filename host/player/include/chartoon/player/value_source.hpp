// Where a player's parameter values come from at a time: an animation (interpolated) or a
// movie script (its frame at that time).
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/parameter.hpp>

#include <memory>

namespace chartoon::player {

class ValueSource {
public:
    virtual ~ValueSource() = default;
    virtual double duration() const = 0;
    // Every parameter of out's profile at time t (neutral where the source says nothing).
    virtual void valuesAt(double t, ParameterValues& out) const = 0;
};

class AnimationSource final : public ValueSource {
public:
    explicit AnimationSource(Animation a) : animation_(std::move(a)) {}
    double duration() const override { return animation_.duration(); }
    void valuesAt(double t, ParameterValues& out) const override { animation_.valuesAt(t, out); }

private:
    Animation animation_;
};

class MovieSource final : public ValueSource {
public:
    explicit MovieSource(MovieScript m) : movie_(std::move(m)) {}
    double duration() const override { return movie_.duration(); }
    // The script's frame nearest to t: played at another rate, frames repeat or drop.
    void valuesAt(double t, ParameterValues& out) const override;

private:
    MovieScript movie_;
};

// A .ctanim or a .ctmovie, by extension.
std::unique_ptr<ValueSource> openValueSource(const std::filesystem::path& file, const Profile& profile,
                                             std::vector<std::string>* warnings = nullptr);

} // namespace chartoon::player
