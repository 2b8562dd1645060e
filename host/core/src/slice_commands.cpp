// Time slices through the registry's operators: cut, copy and paste, also onto other
// channels, mirrored, and into another animation (docs/animation-editor.md, "Time slices").
#include <chartoon/core/score_commands.hpp>
#include <chartoon/error.hpp>
#include <chartoon/registry.hpp>

namespace chartoon::core {

namespace {

const OperatorType& needOperator(const Registry& registry, const char* id) {
    const OperatorType* op = registry.operatorType(id);
    if (!op) throw Error(std::string("no '") + id + "' operator is loaded (the operators plugin provides it)");
    return *op;
}

OperatorCall sliceCall(const std::vector<std::string>& channels, double t0, double t1, const Profile* profile) {
    if (!(t0 >= 0) || !(t1 >= t0)) throw Error("a slice runs from a time at 0 or later to one no earlier");
    OperatorCall call;
    call.t0 = t0;
    call.t1 = t1;
    call.channels = channels;
    call.profile = profile;
    return call;
}

} // namespace

Animation copySlice(const AnimationDocument& doc, const Registry& registry, const std::vector<std::string>& channels, double t0, double t1) {
    Animation scratch = doc.animation(), clip;
    OperatorCall call = sliceCall(channels, t0, t1, nullptr);
    call.clip = &clip;
    runOperator(needOperator(registry, "copy"), scratch, call);
    return clip;
}

Animation cutSlice(AnimationDocument& doc, const Registry& registry, const Profile* profile, const std::vector<std::string>& channels,
                   double t0, double t1) {
    Animation clip;
    OperatorCall call = sliceCall(channels, t0, t1, profile);
    call.clip = &clip;
    doc.apply(needOperator(registry, "cut"), call);
    return clip;
}

void pasteSlice(AnimationDocument& doc, const Registry& registry, const Profile* profile, const Animation& clip, double at,
                const PasteOptions& options, const std::vector<std::string>& channels) {
    if (clip.channels.empty()) throw Error("nothing to paste: copy a slice first");
    OperatorCall call = sliceCall(channels, at, at, profile);
    call.t1 = std::numeric_limits<double>::infinity();
    call.source = &clip;
    call.args = {{"from", "(clip)"}, {"mode", options.insert ? "insert" : "overwrite"}, {"mirror", options.mirror ? "true" : "false"},
                 {"map", options.map}};
    doc.apply(needOperator(registry, "paste"), call);
}

} // namespace chartoon::core
