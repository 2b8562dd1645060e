#include "studio_state.hpp"

#include <chartoon/error.hpp>

namespace chartoon::studio {

StudioState::StudioState(Registry& registry) : registry_(registry), library_(core::PartLibrary::standard()) {
    library_.scan(registry_);
}

void StudioState::setDocument(core::Document doc) {
    document_ = std::make_unique<core::Document>(std::move(doc));
    document_->listen([this](const core::ChangeSet& c) { pending_.merge(c); });
    testValues.clear();
    selection_.clear();
    point_.reset();
    pending_ = {};
    everything_ = true;
    changed(Change::All);
    everything_ = false;
}

const Pose& StudioState::pose() {
    if (!pose_) {
        ParameterValues neutral(document_->face().profile);
        pose_ = chartoon::pose(document_->face(), testMode ? values() : neutral);
    }
    return *pose_;
}

bool StudioState::run(const std::function<void()>& command) {
    std::string problem;
    if (run(command, problem)) return true;
    if (onError) onError(problem);
    return false;
}

bool StudioState::run(const std::function<void()>& command, std::string& problem) {
    try {
        command();
        changed(Change::Document | Change::Selection);
        return true;
    } catch (const Error& e) {
        problem = e.what();
        return false;
    } catch (const std::exception& e) {
        // Calls into plugins are guarded and come back as chartoon::Error; anything else
        // is a bug, reported instead of escaping through a wx handler.
        problem = std::string("unexpected failure (please report it): ") + e.what();
        return false;
    }
}

void StudioState::setTestMode(bool on) {
    testMode = on;
    if (!on) testValues.clear();
    changed(Change::Values | Change::View);
}

void StudioState::resetValues() {
    testValues.clear();
    changed(Change::Values);
}

ParameterValues StudioState::values() const {
    ParameterValues v(document_->face().profile);
    for (const auto& [id, value] : testValues)
        if (document_->face().profile.find(id)) v.set(id, value);
    return v;
}

void StudioState::setValues(const ParameterValues& v) {
    for (std::size_t i = 0; i < v.size(); ++i) testValues[v.profile()[i].id] = v.at(i);
}

void StudioState::changed(int changes) {
    if (changes & static_cast<int>(Change::Document)) {
        const Face& f = document_->face();
        selection_.prune(f);
        if (point_ && (!f.find(point_->component) || point_->index >= f.find(point_->component)->points.size())) point_.reset();
    }
    pose_.reset();
    signalled_ = std::move(pending_);
    pending_ = {};
    for (auto& l : listeners_) l(changes);
    signalled_ = {};
}

} // namespace chartoon::studio
