// Parameters, the face profile, and the piecewise min/neutral/max mapping that lets one
// animation drive faces whose ranges differ (docs/architecture.md, "Model: parameters").
#pragma once

#include <chartoon/export.hpp>

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace chartoon {

struct CHARTOON_API Parameter {
    std::string id;
    std::string label;
    std::string group;
    double min = -1, neutral = 0, max = 1;
    double step = 0; // granularity; 0 = continuous
    // What a mirrored copy of a feature does with it: an anatomical direction ("brow inner
    // end up") is mirrored with the shape; a screen direction ("look right") is kept.
    enum class Direction { Anatomical, Screen };
    Direction direction = Direction::Anatomical;
    int line = 0;    // where it was read from, for messages; not part of the document

    double clamp(double v) const;
    // Clamped to [min, max] and snapped to the granularity, counted from the neutral.
    double quantize(double v) const;
    // -1 at min, 0 at neutral, +1 at max, piecewise linear; clamped and quantized first.
    double normalized(double v) const;
    // The inverse of normalized(): t in [-1, 1] back to a value (clamped, quantized).
    double fromNormalized(double t) const;
    // Empty when valid, otherwise what is wrong (min ≤ neutral ≤ max, min < max, step ≥ 0).
    std::string problem() const;
    friend bool operator==(const Parameter& a, const Parameter& b) {
        return a.id == b.id && a.label == b.label && a.group == b.group && a.min == b.min &&
               a.neutral == b.neutral && a.max == b.max && a.step == b.step && a.direction == b.direction;
    }
};

// What a driven quantity is at the parameter's min, neutral (its rest) and max: the
// piecewise linear map of a normalized value t ∈ [-1, 1].
inline double mapPiecewise(double t, double atMin, double rest, double atMax) {
    return t < 0 ? rest + (-t) * (atMin - rest) : rest + t * (atMax - rest);
}

// The ordered list of a face's parameters.
class CHARTOON_API Profile {
public:
    // Throws chartoon::Error on a duplicate id or an invalid parameter.
    void add(Parameter p);
    bool remove(const std::string& id);
    // Replaces the parameter at i (its id may change); throws chartoon::Error when invalid or
    // when the new id is taken by another parameter.
    void replace(std::size_t i, Parameter p);
    const Parameter* find(const std::string& id) const;
    std::optional<std::size_t> indexOf(const std::string& id) const;
    const std::vector<Parameter>& parameters() const noexcept { return params_; }
    std::size_t size() const noexcept { return params_.size(); }
    const Parameter& operator[](std::size_t i) const { return params_[i]; }
    Parameter& at(std::size_t i) { return params_.at(i); }
    friend bool operator==(const Profile& a, const Profile& b) { return a.params_ == b.params_; }

private:
    void reindex();
    std::vector<Parameter> params_;
    std::unordered_map<std::string, std::size_t> index_;
};

// Values for every parameter of a profile; unset ones are at their neutral.
class CHARTOON_API ParameterValues {
public:
    explicit ParameterValues(const Profile& profile);
    // Throws chartoon::Error for an id the profile does not have.
    void set(const std::string& id, double value);
    void setAt(std::size_t index, double value) { values_.at(index) = value; }
    double get(const std::string& id) const;
    double at(std::size_t i) const { return values_[i]; }
    std::size_t size() const noexcept { return values_.size(); }
    const Profile& profile() const noexcept { return *profile_; }
    void resetToNeutral();

private:
    const Profile* profile_;
    std::vector<double> values_;
};

} // namespace chartoon
