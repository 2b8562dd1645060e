#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/operator.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace chartoon {

bool OperatorCall::selected(const std::string& p) const {
    return channels.empty() || std::find(channels.begin(), channels.end(), p) != channels.end();
}

const std::string& OperatorCall::text(const std::string& key) const {
    static const std::string none;
    auto it = args.find(key);
    return it == args.end() ? none : it->second;
}

double OperatorCall::number(const std::string& key) const {
    auto v = parseNumber(text(key));
    if (!v) throw Error("argument '" + key + "' must be a number, not '" + text(key) + "'");
    return *v;
}

int OperatorCall::integer(const std::string& key) const {
    double v = number(key);
    if (v != std::floor(v)) throw Error("argument '" + key + "' must be a whole number, not '" + text(key) + "'");
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        throw Error("argument '" + key + "' is too large: " + text(key));
    return static_cast<int>(v);
}

bool OperatorCall::flag(const std::string& key) const {
    const std::string& v = text(key);
    return v == "true" || v == "1" || v == "yes";
}

double OperatorCall::neutral(const std::string& p) const {
    const Parameter* par = profile ? profile->find(p) : nullptr;
    return par ? par->neutral : 0;
}

double OperatorCall::clamp(const std::string& p, double v) const {
    const Parameter* par = profile ? profile->find(p) : nullptr;
    return par ? par->clamp(v) : v;
}

namespace {

std::string rangeText(const OperatorArgument& a) {
    const bool lo = std::isfinite(a.minimum), hi = std::isfinite(a.maximum);
    if (lo && hi) return "from " + formatNumber(a.minimum) + " to " + formatNumber(a.maximum);
    if (lo) return "at least " + formatNumber(a.minimum);
    return "at most " + formatNumber(a.maximum);
}

} // namespace

void checkOperatorArguments(const OperatorType& op, std::map<std::string, std::string>& args) {
    const std::string who = "operator '" + op.id + "'";
    for (const auto& [key, value] : args) {
        // The binding captured by name: C++20 allows capturing a structured binding, clang 14
        // (emscripten's) does not yet.
        auto it = std::find_if(op.arguments.begin(), op.arguments.end(), [&key = key](const OperatorArgument& a) { return a.key == key; });
        if (it == op.arguments.end()) {
            std::string known;
            for (const auto& a : op.arguments) known += (known.empty() ? "" : ", ") + a.key;
            throw Error(who + " has no argument '" + key + "'" + (known.empty() ? " (it takes none)" : " (it takes: " + known + ")"));
        }
        using K = OperatorArgument::Kind;
        if (it->kind == K::Number || it->kind == K::Integer) {
            auto v = parseNumber(value);
            if (!v) throw Error(who + ": argument '" + key + "' must be a finite number, not '" + value + "'");
            if (it->kind == K::Integer && *v != std::floor(*v))
                throw Error(who + ": argument '" + key + "' must be a whole number, not '" + value + "'");
            if (*v < it->minimum || *v > it->maximum)
                throw Error(who + ": argument '" + key + "' must be " + rangeText(*it) + ", not " + value);
        }
        if (it->kind == K::Boolean && value != "true" && value != "false" && value != "1" && value != "0" && value != "yes" && value != "no")
            throw Error(who + ": argument '" + key + "' must be true or false, not '" + value + "'");
        if (it->kind == K::Choice && std::find(it->choices.begin(), it->choices.end(), value) == it->choices.end()) {
            std::string list;
            for (const auto& c : it->choices) list += (list.empty() ? "" : ", ") + c;
            throw Error(who + ": argument '" + key + "' is one of " + list + ", not '" + value + "'");
        }
    }
    for (const auto& a : op.arguments) {
        if (args.count(a.key)) continue;
        if (a.required) throw Error(who + " needs the argument '" + a.key + "' (" + a.description + ")");
        args[a.key] = a.defaultValue;
    }
}

void runOperator(const OperatorType& op, Animation& animation, OperatorCall call) {
    const std::string who = "operator '" + op.id + "'";
    checkOperatorArguments(op, call.args);
    if (!std::isfinite(call.t0) || call.t0 < 0 || std::isnan(call.t1))
        throw Error(who + ": the slice must start at a finite time of 0 s or later");
    if (op.usesSlice && call.t1 < call.t0) throw Error(who + ": the slice ends (" + formatNumber(call.t1) + " s) before it starts (" + formatNumber(call.t0) + " s)");
    Animation result = animation;
    try {
        op.run(result, call);
    } catch (const Error& e) {
        throw Error(who + ": " + e.message());
    } catch (const std::exception& e) {
        throw Error(who + " failed: " + e.what());
    } catch (...) {
        throw Error(who + " failed");
    }
    // Whatever the operator did, the result must be an animation CharToon can read back:
    // otherwise refused, and the animation stays as it was.
    std::size_t knots = 0;
    for (auto& c : result.channels) {
        if (!std::is_sorted(c.knots.begin(), c.knots.end(), [](const Knot& x, const Knot& y) { return x.time < y.time; }))
            throw Error(who + " left the knots of '" + c.parameter + "' out of time order");
        for (const auto& k : c.knots) {
            if (!std::isfinite(k.value))
                throw Error(who + " would write a value that is not a finite number into '" + c.parameter + "'; nothing was changed");
            if (!std::isfinite(k.time) || k.time < 0 || k.time > limits::duration)
                throw Error(who + " would move a knot of '" + c.parameter + "' to " + formatNumber(k.time) +
                            " s, outside 0 to " + formatNumber(limits::duration) + " s; nothing was changed");
        }
        knots += c.knots.size();
    }
    if (knots > limits::knotCount)
        throw Error(who + " would make " + std::to_string(knots) + " knots; at most " + std::to_string(limits::knotCount) +
                    " are allowed");
    animation = std::move(result);
}

std::string mirrorParameterId(const std::string& id) {
    // Swap whole dot-separated words only, so that "leftover" stays.
    std::string out;
    std::size_t start = 0;
    while (start <= id.size()) {
        std::size_t dot = id.find('.', start);
        std::string word = id.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        if (word == "left") word = "right";
        else if (word == "right") word = "left";
        else if (word == "l") word = "r";
        else if (word == "r") word = "l";
        out += word;
        if (dot == std::string::npos) break;
        out += '.';
        start = dot + 1;
    }
    return out;
}

} // namespace chartoon
