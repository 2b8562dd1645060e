#include <chartoon/core/commands.hpp>
#include <chartoon/core/commit.hpp>
#include <chartoon/error.hpp>

#include <algorithm>

namespace chartoon::core {
namespace {

std::size_t indexOrThrow(const Face& f, const std::string& id) {
    auto i = f.profile.indexOf(id);
    if (!i) throw Error("the face has no parameter '" + id + "'");
    return *i;
}

} // namespace

void setFaceInfo(Document& doc, const std::string& name, double width, double height, std::optional<Colour> background) {
    if (!(width > 0) || !(height > 0)) throw Error("the canvas needs a positive width and height");
    Commit commit(doc);
    Face& f = commit.face();
    f.name = name;
    f.width = width;
    f.height = height;
    f.background = background;
    commit.push("Change the face's settings");
}

void addParameter(Document& doc, const Parameter& p) {
    Commit commit(doc);
    commit.face().profile.add(p);
    commit.push("Add parameter " + p.id);
}

void addParameters(Document& doc, const std::vector<Parameter>& ps, const std::string& description) {
    Commit commit(doc);
    for (const auto& p : ps) commit.face().profile.add(p);
    commit.push(description);
}

void removeParameter(Document& doc, const std::string& id) {
    Commit commit(doc);
    indexOrThrow(commit.face(), id);
    std::vector<std::string> users;
    for (const auto& c : commit.face().components()) {
        std::vector<std::string> used;
        c->collectParameters(used);
        if (std::find(used.begin(), used.end(), id) != used.end()) users.push_back(c->id);
    }
    if (!users.empty()) {
        std::string list;
        for (const auto& u : users) list += (list.empty() ? "" : ", ") + u;
        throw Error("parameter '" + id + "' is still used by " + list);
    }
    commit.face().profile.remove(id);
    commit.push("Remove parameter " + id);
}

void renameParameter(Document& doc, const std::string& from, const std::string& to) {
    if (from == to) return;
    Commit commit(doc);
    std::size_t i = indexOrThrow(commit.face(), from);
    Parameter p = commit.face().profile[i];
    p.id = to;
    commit.face().profile.replace(i, p);
    Renamer r{[&](const std::string& id) { return id == from ? to : id; }, {}};
    for (auto& c : commit.modifyAll()) c->renameReferences(r);
    commit.push("Rename parameter " + from + " to " + to);
}

void setParameterRange(Document& doc, const std::string& id, double min, double neutral, double max, double step) {
    Commit commit(doc);
    std::size_t i = indexOrThrow(commit.face(), id);
    Parameter p = commit.face().profile[i];
    p.min = min;
    p.neutral = neutral;
    p.max = max;
    p.step = step;
    commit.face().profile.replace(i, p);
    commit.push("Set the range of " + id);
}

void setParameterInfo(Document& doc, const std::string& id, const std::string& label, const std::string& group) {
    Commit commit(doc);
    std::size_t i = indexOrThrow(commit.face(), id);
    Parameter p = commit.face().profile[i];
    p.label = label;
    p.group = group;
    commit.face().profile.replace(i, p);
    commit.push("Describe parameter " + id);
}

} // namespace chartoon::core
