// An open animation — its channels, label tracks and sound — with its undo history. Every
// change is one undoable step that keeps only the channels it changed, so that a score of
// dense tracked data (a knot per frame for ten minutes) does not copy itself per edit; the
// steps of one gesture (a drag) merge into one (docs/animation-editor.md, "Undo").
#pragma once

#include <chartoon/animation_file.hpp>
#include <chartoon/operator.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace chartoon::core {

class AnimationDocument {
public:
    explicit AnimationDocument(AnimationFile content = {}, std::filesystem::path file = {});
    explicit AnimationDocument(Animation a, std::filesystem::path file = {});
    static AnimationDocument open(const std::filesystem::path& file);

    const AnimationFile& content() const { return content_; }
    const Animation& animation() const { return content_.animation; }
    const std::vector<LabelTrack>& labels() const { return content_.labels; }
    const std::filesystem::path& audio() const { return content_.audio; }
    const std::filesystem::path& file() const { return file_; }

    // Runs the operator on the animation as one step ("Smooth 1–2 s"); on failure nothing
    // changes and chartoon::Error says why.
    void apply(const OperatorType& op, const OperatorCall& call);
    // Any other change of the channels, as one step; steps with the same non-empty mergeKey
    // merge until breakMerge() (a drag is one step). A change that changes nothing is no step.
    void replace(Animation a, std::string description, std::string mergeKey = {});
    // The same for a few channels (by parameter; one the animation lacks is added): what a knot
    // edit uses, so that dragging a knot in a score of a million does not copy the rest.
    void replaceChannels(std::vector<Channel> channels, std::string description, std::string mergeKey = {});
    // The label tracks, checked first (checkLabelTracks): refused unchanged when wrong.
    void replaceLabels(std::vector<LabelTrack> labels, std::string description, std::string mergeKey = {});
    void setAudio(std::filesystem::path audio); // empty: no sound
    void breakMerge() { mergeOpen_ = false; }

    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    std::string undoDescription() const { return undo_.empty() ? std::string() : undo_.back().description; }
    std::string redoDescription() const { return redo_.empty() ? std::string() : redo_.back().description; }
    bool undo();
    bool redo();
    // Undoes the last step and forgets it: Redo does not bring it back.
    bool withdraw();
    // Identifies the state the document is in (0 before any step): what autosave compares.
    std::uint64_t serial() const { return serial_; }
    bool modified() const { return serial_ != savedSerial_; }
    // Modified until saved, whatever its history says (a copy recovered from an autosave).
    void markUnsaved() { savedSerial_ = ~std::uint64_t{0}; }
    void save();
    void saveAs(const std::filesystem::path& file);

private:
    // What one step changed: the channels (by parameter; nullopt: not there), the channels'
    // order, the name, the labels and the sound when they changed.
    struct Side {
        std::map<std::string, std::optional<Channel>> channels;
        std::vector<std::string> order; // empty: unchanged
        std::optional<std::string> name;
        std::optional<std::vector<LabelTrack>> labels;
        std::optional<std::filesystem::path> audio;
    };
    struct Step {
        std::string description, mergeKey;
        Side before, after;
        std::uint64_t serial = 0;
    };
    void push(Step s);
    void restore(const Side& side);

    AnimationFile content_;
    std::filesystem::path file_;
    std::vector<Step> undo_, redo_;
    bool mergeOpen_ = false;
    std::uint64_t serial_ = 0, nextSerial_ = 1, savedSerial_ = 0;
};

} // namespace chartoon::core
