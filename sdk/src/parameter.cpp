#include <chartoon/error.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>

namespace chartoon {

double Parameter::clamp(double v) const { return std::clamp(v, min, max); }

double Parameter::quantize(double v) const {
    v = clamp(v);
    if (step <= 0) return v;
    // The nearest step from the neutral that lies inside the range; a tiny slack keeps
    // 0.1 + 3 × 0.3 (= 1.0000000000000002) inside a range ending at 1.
    const double slack = step * 1e-9;
    double k = std::round((v - neutral) / step);
    if (neutral + k * step < min - slack) k = std::ceil((min - neutral) / step - 1e-9);
    if (neutral + k * step > max + slack) k = std::floor((max - neutral) / step + 1e-9);
    return clamp(neutral + k * step);
}

double Parameter::normalized(double v) const {
    v = quantize(v);
    if (v < neutral) return neutral > min ? (v - neutral) / (neutral - min) : 0.0;
    if (v > neutral) return max > neutral ? (v - neutral) / (max - neutral) : 0.0;
    return 0.0;
}

double Parameter::fromNormalized(double t) const {
    t = std::clamp(t, -1.0, 1.0);
    return quantize(t < 0 ? neutral + t * (neutral - min) : neutral + t * (max - neutral));
}

std::string Parameter::problem() const {
    if (id.empty()) return "a parameter needs an id";
    if (!(min < max)) return "parameter '" + id + "': min (" + formatNumber(min) + ") must be below max (" + formatNumber(max) + ")";
    if (neutral < min || neutral > max)
        return "parameter '" + id + "': neutral " + formatNumber(neutral) + " is outside [" + formatNumber(min) + ", " + formatNumber(max) + "]";
    if (step < 0) return "parameter '" + id + "': step must not be negative";
    return {};
}

void Profile::add(Parameter p) {
    if (auto why = p.problem(); !why.empty()) throw Error(why);
    if (index_.count(p.id)) throw Error("parameter '" + p.id + "' is declared twice");
    index_.emplace(p.id, params_.size());
    params_.push_back(std::move(p));
}

bool Profile::remove(const std::string& id) {
    auto it = index_.find(id);
    if (it == index_.end()) return false;
    params_.erase(params_.begin() + static_cast<std::ptrdiff_t>(it->second));
    reindex();
    return true;
}

void Profile::replace(std::size_t i, Parameter p) {
    if (i >= params_.size()) throw Error("no parameter at position " + std::to_string(i));
    if (auto why = p.problem(); !why.empty()) throw Error(why);
    if (auto other = indexOf(p.id); other && *other != i) throw Error("parameter '" + p.id + "' already exists");
    params_[i] = std::move(p);
    reindex();
}

void Profile::reindex() {
    index_.clear();
    for (std::size_t i = 0; i < params_.size(); ++i) index_.emplace(params_[i].id, i);
}

const Parameter* Profile::find(const std::string& id) const {
    auto it = index_.find(id);
    return it == index_.end() ? nullptr : &params_[it->second];
}

std::optional<std::size_t> Profile::indexOf(const std::string& id) const {
    auto it = index_.find(id);
    if (it == index_.end()) return std::nullopt;
    return it->second;
}

ParameterValues::ParameterValues(const Profile& profile) : profile_(&profile) { resetToNeutral(); }

void ParameterValues::resetToNeutral() {
    values_.resize(profile_->size());
    for (std::size_t i = 0; i < values_.size(); ++i) values_[i] = (*profile_)[i].neutral;
}

void ParameterValues::set(const std::string& id, double value) {
    auto i = profile_->indexOf(id);
    if (!i) throw Error("the face has no parameter '" + id + "'");
    values_[*i] = value;
}

double ParameterValues::get(const std::string& id) const {
    auto i = profile_->indexOf(id);
    if (!i) throw Error("the face has no parameter '" + id + "'");
    return values_[*i];
}

} // namespace chartoon
